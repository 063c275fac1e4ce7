# One folder per area; each folder registers its own tests.
# Labels: default run = everything not labelled `validation` or `stability`.
foreach(sub unit gravity cosmology cooling potentials schemes tasks params cli io engine restart geometry mpi validation stability)
  add_subdirectory(${sub})
endforeach()
