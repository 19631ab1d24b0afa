# docs/embedding.md shows docs/examples/embed.c verbatim (the file ctest builds and runs).
file(READ ${DOC} doc)
file(READ ${EXAMPLE} example)
string(FIND "${doc}" "```c\n${example}```\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC} does not show ${EXAMPLE} verbatim in a ```c block: copy the file into it")
endif()
