add_executable(brdfgen main.cpp options.cpp cmd_emit.cpp cmd_list.cpp cmd_check.cpp cmd_devices.cpp cmd_vectors.cpp cmd_compare.cpp cmd_compile.cpp cmd_golden.cpp cmd_properties.cpp cmd_render.cpp cmd_identify.cpp cmd_merge.cpp cmd_recommend.cpp shard.cpp pipeline_cache.cpp)
target_link_libraries(brdfgen PRIVATE brdfgen_conformance CLI11::CLI11)
