# `recommend` (the cheapest variant within an error budget that is stable for a scene): the budget,
# the scene's domain, the search. Part of brdfgen_conformance, as compare/ and properties/ are.
target_sources(brdfgen_conformance PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/budget.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/domain.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recommend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report.cpp)
