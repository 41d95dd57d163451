# The fluid: the staggered-grid Navier-Stokes step over MPI ranks with hypre's solvers (a library
# the tests link) and the executable.
file(GLOB_RECURSE UROSIM_FLUID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UROSIM_FLUID_SOURCES EXCLUDE REGEX ".*/fluid/main\\.cpp$")
add_library(urosim_fluid_lib STATIC ${UROSIM_FLUID_SOURCES})
target_link_libraries(urosim_fluid_lib PUBLIC urosim_common urosim_coupler urosim::hypre)
add_executable(fluid main.cpp)
target_link_libraries(fluid PRIVATE urosim_fluid_lib)
