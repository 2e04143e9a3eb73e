// The formats a depth buffer can have. A plain vocabulary type: the analysis
// chooses one (analysis/depth_precision.hpp) and gl/ allocates it.
#pragma once

namespace pv {

enum class DepthFormat { Fixed24, Float32 };  // GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F

}  // namespace pv
