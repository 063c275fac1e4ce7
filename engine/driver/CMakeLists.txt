# engine/driver: the step loop and the state the modules share (driver.hpp, module.hpp).
add_library(sphs_driver STATIC driver.cpp particle_state.cpp)
target_link_libraries(sphs_driver PUBLIC sphs_modules)
