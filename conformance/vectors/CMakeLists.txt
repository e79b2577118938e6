add_library(brdfgen_vectors STATIC vectors.cpp random.cpp random_batch.cpp peak.cpp geometry.cpp extremes.cpp)
target_include_directories(brdfgen_vectors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brdfgen_vectors PUBLIC fmt::fmt)
# random_batch.cpp's AVX-512 and AVX2 blocks must be makeRandom's double operations: no contraction
# (a fused a * b + c rounds once where makeRandom rounds twice); no errno, so std::sqrt vectorizes
# (its results are the same).
set_source_files_properties(random_batch.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
