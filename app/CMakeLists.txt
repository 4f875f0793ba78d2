add_executable(drycell main.cpp)
target_link_libraries(drycell PRIVATE drycell_driver CLI11::CLI11)
