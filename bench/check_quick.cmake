# CTest: runs breach-bench --quick at 160x90 with 2 frames and checks bench.csv has exactly the documented columns
# and at least one measured row per variant that exists in this build. Arguments: BENCH, OUT.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${BENCH} --quick --frames 2 --warmup 1 --size 160x90 --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "breach-bench exited ${rc}\n${stdout}\n${stderr}")
endif()
foreach(f bench.csv bench.json)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "${OUT}/${f} was not written\n${stdout}\n${stderr}")
  endif()
endforeach()
file(STRINGS ${OUT}/bench.csv lines)
list(GET lines 0 header)
set(expected "machine,date,commit,gl_vendor,gl_renderer,gl_version,backend,variant,path,scene,objects,meshes,dynamic,\
width,height,frames,package_ms_median,package_ms_p95,upload_ms_median,upload_ms_p95,cull_ms_median,cull_ms_p95,\
submit_ms_median,submit_ms_p95,cpu_total_ms_median,cpu_total_ms_p95,cpu_total_ms_p99,frame_ms_median,\
gpu_upload_ms_median,gpu_cull_ms_median,gpu_draw_ms_median,gpu_frame_ms_median,gpu_frame_ms_p95,gl_calls,\
draw_calls,visible,triangles,psnr,max_diff,note,error")
if(NOT header STREQUAL expected)
  message(FATAL_ERROR "bench.csv header differs:\n  got      ${header}\n  expected ${expected}")
endif()
list(LENGTH lines n)
if(n LESS 10)
  message(FATAL_ERROR "bench.csv has only ${n} lines\n${stdout}")
endif()
# direct and indirect exist in every build: each must have rows without an error.
foreach(v direct indirect)
  set(found 0)
  foreach(line IN LISTS lines)
    if(line MATCHES ",${v},[^,]*,synthetic," AND line MATCHES ",$")
      set(found 1)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "no error-free synthetic row for variant ${v}\n${stdout}")
  endif()
endforeach()
message(STATUS "bench.csv: ${n} lines, header ok")
