# The CPU reference is header-only templates (double and Interval<F>); this target
# carries the include path and the generator's term table it evaluates.
add_library(brdfgen_reference INTERFACE)
target_include_directories(brdfgen_reference INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(brdfgen_reference INTERFACE brdfgen_gen)
