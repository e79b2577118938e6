# The commands as a library (the whole CLI definition: cli/commands.h defineCommands), so that
# tests can walk it; main.cpp parses with it.
add_library(brdfgen_cli STATIC app.cpp options.cpp cmd_emit.cpp cmd_list.cpp cmd_check.cpp check_key_space.cpp cmd_devices.cpp cmd_vectors.cpp cmd_compare.cpp cmd_compile.cpp cmd_golden.cpp cmd_properties.cpp cmd_render.cpp cmd_identify.cpp cmd_merge.cpp cmd_recommend.cpp shard.cpp pipeline_cache.cpp pipeline_index.cpp compile_first.cpp file_options.cpp)
target_link_libraries(brdfgen_cli PUBLIC brdfgen_conformance CLI11::CLI11)
add_executable(brdfgen main.cpp)
target_link_libraries(brdfgen PRIVATE brdfgen_cli)
