# Writes OUT: a C++ file that defines each shader file's text as a string,
# so the binary needs no shader files at run time. Args: OUT, FILES (|-separated).
set(body "// Generated from shaders/ by cmake/embed_shaders.cmake; do not edit.\n#include <string_view>\nnamespace pv::shaders {\n")
string(REPLACE "|" ";" FILES "${FILES}")
foreach(f ${FILES})
  get_filename_component(name ${f} NAME)
  string(MAKE_C_IDENTIFIER ${name} ident)
  file(READ ${f} text)
  string(APPEND body "extern const std::string_view ${ident};\nconst std::string_view ${ident} = R\"pvshader(${text})pvshader\";\n")
endforeach()
string(APPEND body "}\n")
file(WRITE ${OUT}.tmp "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
