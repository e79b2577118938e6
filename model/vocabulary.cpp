#include "model/vocabulary.h"

#include "model/interval.h"
#include "model/vocabulary_check.h"

namespace brdfgen {

namespace {
constexpr VocabularyWord kWords[] = {
#define BRDF_WORD(kind, word, signature, glsl32, glsl16, hlsl32, hlsl16, reason) \
  {WordKind::kind, #word, #signature, {glsl32, glsl16, hlsl32, hlsl16}, reason},
#include "model/vocabulary.def"
#undef BRDF_WORD
};
}  // namespace

std::span<const VocabularyWord> vocabulary() { return kWords; }

std::string_view name(WordKind k) {
  switch (k) {
    case WordKind::type: return "type";
    case WordKind::constant: return "constant";
    case WordKind::function: return "function";
    case WordKind::clamp: return "clamp";
  }
  return "?";
}

// Every scalar type of the reference defines every word (model/vocabulary_check.h).
static_assert(ref::definesVocabulary<double>());
static_assert(ref::definesVocabulary<ref::Interval<ref::Format::fp32>>());
static_assert(ref::definesVocabulary<ref::Interval<ref::Format::fp16>>());

}  // namespace brdfgen
