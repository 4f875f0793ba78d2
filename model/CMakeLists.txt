file(GLOB MODEL_SOURCES CONFIGURE_DEPENDS *.cpp effects/*.cpp)
add_library(drycell_model STATIC ${MODEL_SOURCES})
target_include_directories(drycell_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(drycell_model PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
