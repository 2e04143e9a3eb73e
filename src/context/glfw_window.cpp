// GLFW window context (placeholder until the window work lands).
