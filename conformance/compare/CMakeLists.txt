# `compare` (error against run time): ground truth, model error, timing kernel, reports.
# Part of brdfgen_conformance, so the CLI and the tests get it with the rest of the suite.
target_sources(brdfgen_conformance PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/ground_truth.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timing_kernel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/compare.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/error_chart.cpp)
