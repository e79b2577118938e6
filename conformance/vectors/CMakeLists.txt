add_library(brdfgen_vectors STATIC vectors.cpp random.cpp peak.cpp geometry.cpp extremes.cpp)
target_include_directories(brdfgen_vectors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brdfgen_vectors PUBLIC fmt::fmt)
