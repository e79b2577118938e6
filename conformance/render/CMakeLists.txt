# Pictures drawn by the device: sphere charts, lobe plots, heat maps; PNG via libpng.
target_sources(brdfgen_conformance PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/font.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/charts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/device_pictures.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/canvas_layout.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/compare_pictures.cpp)
target_link_libraries(brdfgen_conformance PUBLIC PNG::PNG)
