# Writes OUT: a C++ file holding every file under DIR as a string, sorted by path, so
# that the generated code is deterministic.
file(GLOB_RECURSE files RELATIVE ${DIR} ${DIR}/*.tmpl)
list(SORT files)
set(body "")
foreach(f ${files})
  file(READ ${DIR}/${f} text)
  string(FIND "${text}" ")brdfgen_tmpl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${f} contains the raw-string delimiter")
  endif()
  string(APPEND body "    {\"${f}\", R\"brdfgen_tmpl(${text})brdfgen_tmpl\"},\n")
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
