// WGSL's declarations, rewritten from the templates' C-style ones: the one place where WGSL's
// grammar differs from GLSL's and HLSL's beyond the words vocabulary.def spells.
//   real3 f(real a, real3 b)      ->  fn f(a: real, b: real3) -> real3
//   real x = e;                   ->  let x: real = e;       (var when the text assigns x again)
//   real3 l;                      ->  var l: real3;
// The types stay neutral words (spell() spells them afterwards). Templates that WGSL cannot
// take this way (out parameters, preprocessor lines) are refused with std::logic_error: the
// templates are brdfgen's own, so that is a bug of brdfgen, not of the user's input.
#pragma once
#include <string>
#include <string_view>

namespace brdfgen {

std::string wgslDeclarations(std::string_view neutralText);

}  // namespace brdfgen
