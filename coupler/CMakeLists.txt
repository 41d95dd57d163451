# The coupler library that both executables link (issue 6); neither includes the other's headers.
file(GLOB UROSIM_COUPLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(urosim_coupler STATIC ${UROSIM_COUPLER_SOURCES})
target_link_libraries(urosim_coupler PUBLIC urosim_common MPI::MPI_CXX)
