# Writes OUT: a C++ file holding every file under DIR as a string, sorted by path, so
# that the generated code is deterministic. A term template (DIR/<family>/<Name>.tmpl) is held
# in its forms (model/template_forms.cmake): <Name>.tmpl, and <Name>Eps.tmpl where it has one.
include(${CMAKE_CURRENT_LIST_DIR}/../model/template_forms.cmake)
file(GLOB_RECURSE files RELATIVE ${DIR} ${DIR}/*.tmpl)
list(SORT files)
set(body "")
foreach(f ${files})
  if(f MATCHES "^[^/]+/[^/]+$")
    brdfgen_template_forms(${DIR} ${f} shader)
  else()
    file(READ ${DIR}/${f} text)
    set(BRDFGEN_FORMS ${f})
    set(BRDFGEN_HEADER_${f} "")
    set(BRDFGEN_CODE_${f} "${text}")
  endif()
  foreach(form ${BRDFGEN_FORMS})
    set(text "${BRDFGEN_HEADER_${form}}${BRDFGEN_CODE_${form}}")
    string(FIND "${text}" ")brdfgen_tmpl\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${f} contains the raw-string delimiter")
    endif()
    string(APPEND body "    {\"${form}\", R\"brdfgen_tmpl(${text})brdfgen_tmpl\"},\n")
  endforeach()
endforeach()
file(WRITE ${OUT}.tmp "// Generated from templates/ by gen/embed_templates.cmake. Do not edit.
#include \"gen/template_store.h\"

#include <map>
#include <stdexcept>

namespace brdfgen {
namespace {
const std::map<std::string_view, std::string_view>& store() {
  static const std::map<std::string_view, std::string_view> files = {
${body}  };
  return files;
}
}  // namespace

std::string_view templateText(std::string_view name) {
  auto it = store().find(name);
  if (it == store().end()) throw std::logic_error(\"template not embedded: \" + std::string(name));
  return it->second;
}

std::vector<std::string_view> templateNames() {
  std::vector<std::string_view> out;
  for (const auto& [name, text] : store()) out.push_back(name);
  return out;
}
}  // namespace brdfgen
")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
