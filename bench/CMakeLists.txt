# The benchmark's floor program (not a test): see bench/README.md.
add_executable(rotkit_floor floor.cpp)
target_link_libraries(rotkit_floor PRIVATE rotkit_io)
