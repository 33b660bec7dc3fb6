# Turns a text file into a C++ header holding it as a raw string literal, at build time:
#   cmake -DIN=page/index.html -DOUT=run_page_html.h -DNAME=kRunPageHtml -P embed_text.cmake
file(READ "${IN}" content)
string(FIND "${content}" ")ohtext\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )ohtext\"")
endif()
file(WRITE "${OUT}" "// Generated from ${IN} by embed_text.cmake: edit that file instead.\n#pragma once\nstatic const char ${NAME}[] = R\"ohtext(${content})ohtext\";\n")
