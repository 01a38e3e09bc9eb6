# gimbal_set_warnings(<target>): the one place that sets compiler warnings.
function(gimbal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(GIMBAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
