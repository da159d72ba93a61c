# quadflow_write_if_changed(<file> <content>): writes content to file only when it differs
# from what the file holds, so that a generated source that did not change recompiles
# nothing (the embedded patterns, the version header)
function(quadflow_write_if_changed file content)
  set(current "")
  if(EXISTS ${file})
    file(READ ${file} current)
  endif()
  if(NOT current STREQUAL content)
    file(WRITE ${file} "${content}")
  endif()
endfunction()
