# Finds the OpenCV 4 modules this project uses from Debian's per-module packages
# (libopencv-{core,imgproc,imgcodecs,highgui}-dev). Those packages ship no OpenCVConfig.cmake (that comes only
# with libopencv-dev, which pulls ~260 packages), so the libraries are located directly.
# Defines imported targets opencv::core, opencv::imgproc, opencv::imgcodecs and, when found, opencv::highgui.
find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
foreach(m core imgproc imgcodecs highgui)
  find_library(OpenCVModules_${m}_LIBRARY NAMES opencv_${m})
  if(OpenCVModules_INCLUDE_DIR AND OpenCVModules_${m}_LIBRARY AND NOT TARGET opencv::${m})
    add_library(opencv::${m} UNKNOWN IMPORTED)
    set_target_properties(opencv::${m} PROPERTIES
      IMPORTED_LOCATION ${OpenCVModules_${m}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${OpenCVModules_INCLUDE_DIR})
  endif()
endforeach()
set(OpenCVModules_highgui_FOUND FALSE)
if(TARGET opencv::highgui)
  set(OpenCVModules_highgui_FOUND TRUE)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules REQUIRED_VARS
  OpenCVModules_INCLUDE_DIR OpenCVModules_core_LIBRARY OpenCVModules_imgproc_LIBRARY OpenCVModules_imgcodecs_LIBRARY)
