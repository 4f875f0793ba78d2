# The driver (docs/architecture.md): `drycell run` and `drycell probe` join the
# model's sweep, io's run-folder writers and the checkpoint policy. Only app/
# and the tests link it (tools/check_includes.py keeps it so).
add_library(drycell_driver STATIC run.cpp probe.cpp)
target_include_directories(drycell_driver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(drycell_driver PUBLIC drycell_io)
