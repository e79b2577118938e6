# Physical properties measured on the device from the emitted include.
target_sources(brdfgen_conformance PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/term_probe.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/properties.cpp)
