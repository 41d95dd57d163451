file(GLOB_RECURSE UROSIM_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UROSIM_COMMON_SOURCES EXCLUDE REGEX "/tools/")
add_library(urosim_common STATIC ${UROSIM_COMMON_SOURCES})
target_include_directories(urosim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(urosim_common SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(urosim_common PUBLIC Eigen3::Eigen yaml-cpp MPI::MPI_CXX ${HDF5_C_LIBRARIES}
                                           urosim_warnings)
# `run` merges the two sides' summaries with it when a side of a coupled job died.
add_executable(merge_summaries tools/merge_summaries.cpp)
target_link_libraries(merge_summaries PRIVATE urosim_common)
