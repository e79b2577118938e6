# Writes OUT: the body of every term template (DIR/<family>/*.tmpl, sorted by path) as C++,
# for model/brdf_direct.h to #include inside `struct Terms<real>`, in its forms (Name, NameEps:
# model/template_forms.cmake). The template is the only written body of a term; this is a spelling change:
#   - comments are dropped (the template is where a term's paper and reasons are read);
#   - every numeric literal L becomes real(L), the format's own constant, so a literal-only
#     subexpression such as 2.0 / 3.0 is judged as the shader's arithmetic in `real`, the
#     way every other operation is, and never folded in double;
#   - an out parameter `out realN x` becomes `realN& x`.
# `#line` directives point compiler errors at the template's own lines.
include(${CMAKE_CURRENT_LIST_DIR}/template_forms.cmake)
file(GLOB files RELATIVE ${DIR} ${DIR}/*/*.tmpl)
list(SORT files)
set(body "")
foreach(f ${files})
  brdfgen_template_forms(${DIR} ${f} reference)
  foreach(form ${BRDFGEN_FORMS})
    set(text "${BRDFGEN_CODE_${form}}")
    string(REGEX REPLACE "//[^\n]*" "" text "${text}")
    # A literal starts after a character that cannot end an identifier or another literal.
    string(REGEX REPLACE
           "([^A-Za-z0-9_.])([0-9]+\\.[0-9]*([eE][-+]?[0-9]+)?|[0-9]+[eE][-+]?[0-9]+|\\.[0-9]+([eE][-+]?[0-9]+)?|[0-9]+)"
           "\\1real(\\2)" text "${text}")
    string(REGEX REPLACE "([^A-Za-z0-9_])out (real[234]?) " "\\1\\2& " text "${text}")
    string(APPEND body "#line ${BRDFGEN_CODE_LINE} \"templates/${f}\"\n${text}\n")
  endforeach()
endforeach()
file(WRITE ${OUT}.tmp "// Generated from templates/*/*.tmpl by model/reference_terms.cmake. Do not edit: edit the template.
// #included inside struct brdfgen::ref::Terms<real> (model/brdf_direct.h).
${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
