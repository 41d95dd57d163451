file(GLOB_RECURSE UROSIM_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(urosim_common STATIC ${UROSIM_COMMON_SOURCES})
target_include_directories(urosim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(urosim_common SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(urosim_common PUBLIC Eigen3::Eigen yaml-cpp MPI::MPI_CXX ${HDF5_C_LIBRARIES}
                                           urosim_warnings)
