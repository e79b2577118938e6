// The compile-time half of the vocabulary table (model/vocabulary.def): whether a scalar type
// defines every function word with its signature and every constant. Generated from the table,
// so a word added there and not implemented for a scalar type fails the build at
//   static_assert(ref::definesVocabulary<T>());
// with the word and its signature in the message. Include it after the scalar type's
// vocabulary is declared; functions of class types are found by argument-dependent lookup
// where the check is instantiated, those of double by ordinary lookup here (model/math.h).
#pragma once
#include <concepts>

#include "model/math.h"

namespace brdfgen::ref {
namespace vocabulary_check {

// A signature as a value: Signature<real(real, real)>{}.
template <class S>
struct Signature {};

// defines_<word>(Signature<R(A...)>{}): word(a...) is a call that returns R.
#define BRDF_WORD(kind, word, signature, ...) BRDF_VOCABULARY_CHECK_##kind(word)
#define BRDF_VOCABULARY_CHECK_type(word)
#define BRDF_VOCABULARY_CHECK_constant(word)
#define BRDF_VOCABULARY_CHECK_function(word)          \
  template <class R, class... A>                      \
  constexpr bool defines_##word(Signature<R(A...)>) { \
    return requires(A... a) {                         \
      { word(a...) } -> std::same_as<R>;              \
    };                                                \
  }
#define BRDF_VOCABULARY_CHECK_clamp BRDF_VOCABULARY_CHECK_function
#include "model/vocabulary.def"
#undef BRDF_WORD
#undef BRDF_VOCABULARY_CHECK_type
#undef BRDF_VOCABULARY_CHECK_constant
#undef BRDF_VOCABULARY_CHECK_function
#undef BRDF_VOCABULARY_CHECK_clamp

}  // namespace vocabulary_check

// True, or a static_assert naming the first word T lacks.
template <class T>
constexpr bool definesVocabulary() {
  using real = T;
  using real3 = Vec3<T>;
#define BRDF_WORD(kind, word, signature, ...) BRDF_VOCABULARY_ASSERT_##kind(word, signature)
#define BRDF_VOCABULARY_ASSERT_type(word, signature)
#define BRDF_VOCABULARY_ASSERT_constant(word, signature) \
  static_assert(                                         \
      requires { signature(word); }, "vocabulary.def: the scalar type has no constant " #word);
#define BRDF_VOCABULARY_ASSERT_function(word, signature)                                    \
  static_assert(vocabulary_check::defines_##word(vocabulary_check::Signature<signature>{}), \
                "vocabulary.def: the scalar type does not define " #word " as " #signature);
#define BRDF_VOCABULARY_ASSERT_clamp BRDF_VOCABULARY_ASSERT_function
#include "model/vocabulary.def"
#undef BRDF_WORD
#undef BRDF_VOCABULARY_ASSERT_type
#undef BRDF_VOCABULARY_ASSERT_constant
#undef BRDF_VOCABULARY_ASSERT_function
#undef BRDF_VOCABULARY_ASSERT_clamp
  return true;
}

}  // namespace brdfgen::ref
