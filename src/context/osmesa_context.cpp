// OSMesa context (placeholder).
