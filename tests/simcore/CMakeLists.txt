# simcore tests. One include per concept so that work on different concepts
# touches different files.
include(${CMAKE_CURRENT_SOURCE_DIR}/foundation.cmake)
foreach(concept tissue suture collision tools tracker runtime metrics)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concept}.cmake)
        include(${CMAKE_CURRENT_SOURCE_DIR}/${concept}.cmake)
    endif()
endforeach()
