# q3d_warnings(target): the warning set lib/ is kept clean of (-Wall -Wextra -Wconversion -Wshadow),
# as errors when Q3D_WARNINGS_AS_ERRORS is on (CI turns it on).
function(q3d_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wconversion -Wshadow)
    if(Q3D_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
