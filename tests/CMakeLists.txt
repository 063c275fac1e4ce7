# One folder per area; each folder registers its own tests.
# Labels: default run = everything not labelled `validation` or `stability`.
foreach(sub unit schemes tasks params cli io engine restart geometry validation stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
