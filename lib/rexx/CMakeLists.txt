add_library(rs_rexx STATIC
  builtins.cpp
  builtins_conversion.cpp
  builtins_environment.cpp
  builtins_math.cpp
  builtins_number.cpp
  builtins_string.cpp
  builtins_word.cpp
  control.cpp
  errors.cpp
  instructions.cpp
  interpreter.cpp
  lexer.cpp
  number.cpp
  parser.cpp
  rexx.cpp
)
target_link_libraries(rs_rexx PUBLIC rs_script rs_base)
# Every clause of a scene script runs through this library; unoptimised it is over ten times
# slower, which would turn the one-second runaway-loop limit into ten seconds in Debug builds.
target_compile_options(rs_rexx PRIVATE $<$<CONFIG:Debug>:-O2>)
