# cmake -DINPUT=file -DOUTPUT=header -DSYMBOL=name -P EmbedText.cmake
# Writes a header holding the text of INPUT as a raw string literal. A text longer than
# the 64 KiB that compilers must support (the report's chart library, ~1 MB) is fine for
# GCC and Clang; the pragma silences -Woverlength-strings (-Wpedantic) for it alone.
file(READ ${INPUT} content)
set(delim "polywear_embed")
string(FIND "${content}" ")${delim}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )${delim}\"")
endif()
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n#pragma once\n"
  "#pragma GCC diagnostic push\n#pragma GCC diagnostic ignored \"-Woverlength-strings\"\n"
  "inline constexpr const char* ${SYMBOL} = R\"${delim}(${content})${delim}\";\n"
  "#pragma GCC diagnostic pop\n")
