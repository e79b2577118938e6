// Every scalar type of the reference defines every word of model/vocabulary.def
// (model/vocabulary_check.h): double (model/math.h) and Interval<F> for each format
// (model/interval.h). Nearest<F> is checked in model/auto_clamp.cpp, the specializer's
// Stepped<F> in gen/specialize/evaluator.h.
#include "model/interval.h"
#include "model/vocabulary_check.h"

namespace brdfgen::ref {

static_assert(definesVocabulary<double>());
static_assert(definesVocabulary<Interval<Format::fp32>>());
static_assert(definesVocabulary<Interval<Format::fp16>>());

}  // namespace brdfgen::ref
