# Build-speed switches for a clean build on few cores (issue 17). Measured figures: README,
# "First run". Precompiled headers parse Eigen, nlohmann json, fmt and Qt once per library
# instead of once per source file.
option(CHAOREO_PCH "Precompile the heavy third-party headers of each library (preset demo: ON)" OFF)

# With ccache as the launcher, precompiled headers are cacheable only with this sloppiness;
# without it ccache falls back to running the compiler on every call.
if(CHAOREO_PCH AND CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

set(chaoreo_pch_std <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <limits> <map>
    <memory> <optional> <span> <stdexcept> <string> <string_view> <vector>)
set(chaoreo_pch_core ${chaoreo_pch_std} <Eigen/Core> <Eigen/Geometry> <fmt/format.h>
    <nlohmann/json.hpp>)

# chaoreo_precompile(TARGET header...): private, so dependants are not forced onto it.
function(chaoreo_precompile target)
  if(CHAOREO_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
