# Warnings and sanitizers as INTERFACE targets, applied to papilio's own code only.
add_library(papilio_warnings INTERFACE)
target_compile_options(papilio_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor)

set(PAPILIO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
add_library(papilio_sanitizers INTERFACE)
if(PAPILIO_SANITIZE)
  target_compile_options(papilio_sanitizers INTERFACE -fsanitize=${PAPILIO_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(papilio_sanitizers INTERFACE -fsanitize=${PAPILIO_SANITIZE})
endif()
