# Runs unfurl-viewer under Xvfb and checks what it did.
#   cmake -DXVFB_RUN=... -DVIEWER=... -DCHECK=... [-DOUT=shot.png] [-DOBJ=path] [-DARGS=a|b|c]
#         [-DCHECK_ARGS=a|b] [-DEXPECT_FAIL=ON] [-DEXPECT_OUTPUT=regex] [-DREOPEN=file] -P viewer_smoke.cmake
# ARGS: the viewer's arguments ('|' separated; default none). With OUT, adds --frames 5 --screenshot
# OUT and checks the screenshot with CHECK (unfurl_png_check OUT CHECK_ARGS, default "64": not blank),
# restricted to the scene region the viewer prints ("scene region X,Y WxH": --region X,Y,W,H).
# With OBJ set, first writes a small mesh with texture coordinates there (a wavy 20 x 12 grid) and
# shows it. EXPECT_FAIL: the viewer must exit non-zero with exactly one line on stderr starting
# "unfurl-viewer: ". EXPECT_OUTPUT: a regex stdout must match. REOPEN: afterwards, open that file (a
# mesh the first run exported) in the viewer for 2 frames; it must exit 0. DPI: the X resource
# Xft.dpi is set to it (xrdb) before the viewer starts, which GLFW reads as the monitor's content
# scale (DPI / 96): the high-DPI path on a virtual screen.
string(REPLACE "|" ";" args "${ARGS}")
if(OUT)
  list(APPEND args --frames 5 --screenshot ${OUT})
  file(REMOVE "${OUT}")
endif()
if(OBJ)
  set(obj "# wavy grid with vt, written by viewer_smoke.cmake\n")
  foreach(j RANGE 0 12)
    foreach(i RANGE 0 20)
      math(EXPR x "${i} * 10")
      math(EXPR y "${j} * 10")
      # z: a coarse integer bump pattern (CMake has no floating point).
      math(EXPR z "((${i} % 4) * (${j} % 3)) * 2")
      string(APPEND obj "v ${x} ${y} ${z}\nvt ${x} ${y}\n")
    endforeach()
  endforeach()
  foreach(j RANGE 0 11)
    foreach(i RANGE 0 19)
      math(EXPR a "${i} + 21 * ${j} + 1")
      math(EXPR b "${a} + 1")
      math(EXPR c "${a} + 22")
      math(EXPR d "${a} + 21")
      string(APPEND obj "f ${a}/${a} ${b}/${b} ${c}/${c}\nf ${a}/${a} ${c}/${c} ${d}/${d}\n")
    endforeach()
  endforeach()
  file(WRITE "${OBJ}" "${obj}")
  list(PREPEND args ${OBJ})
endif()
# Runs the viewer with `viewer_args` under Xvfb into rc, out, err. It gives xvfb-run an X authority
# file of our own: without -f, xvfb-run makes a temporary directory, and when removing it fails at
# exit (seen under parallel ASan runs) it prints its own error line into the viewer's stderr and
# exits 5.
macro(run_viewer)
  string(RANDOM LENGTH 12 auth_tag)
  set(auth_dir "/tmp/unfurl-viewer-xauth-${auth_tag}")
  file(MAKE_DIRECTORY "${auth_dir}")
  file(TOUCH "${auth_dir}/Xauthority")
  set(launch ${VIEWER})
  set(server "-screen 0 1600x1000x24")
  if(DPI)
    # -noreset: the server would otherwise reset, dropping the resource, when xrdb disconnects.
    set(server "${server} -noreset")
    set(launch sh -c "echo \"Xft.dpi: $0\" | xrdb -nocpp -merge && exec \"$@\"" ${DPI} ${VIEWER})
  endif()
  execute_process(
    COMMAND ${XVFB_RUN} -a -f "${auth_dir}/Xauthority" -s "${server}" ${launch} ${viewer_args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 100)
  file(REMOVE_RECURSE "${auth_dir}")
endmacro()
set(viewer_args ${args})
run_viewer()
message("${out}${err}")
if(EXPECT_FAIL)
  if(rc EQUAL 0)
    message(FATAL_ERROR "unfurl-viewer exited 0; expected a failure")
  endif()
  # A ';' in the message would split CMake's match list: count on a copy without them.
  string(REPLACE ";" "," err_plain "${err}")
  string(REGEX MATCHALL "unfurl-viewer: [^\n]*\n" lines "${err_plain}")
  string(REGEX MATCHALL "\n" newlines "${err_plain}")
  list(LENGTH lines n_lines)
  list(LENGTH newlines n_newlines)
  if(NOT n_lines EQUAL 1 OR NOT n_newlines EQUAL 1)
    message(FATAL_ERROR "expected one line 'unfurl-viewer: ...' on stderr, got:\n${err}")
  endif()
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "unfurl-viewer exited with ${rc}")
endif()
if(EXPECT_OUTPUT AND NOT out MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_OUTPUT}'")
endif()
if(OUT)
  if(NOT EXISTS "${OUT}")
    message(FATAL_ERROR "no screenshot at ${OUT}")
  endif()
  if(NOT CHECK_ARGS)
    set(CHECK_ARGS 64)
  endif()
  string(REPLACE "|" ";" check_args "${CHECK_ARGS}")
  # The checks look at the scene's part of the screenshot, which the viewer prints (right of the
  # sidebar; the whole window with --hide-panels).
  if(out MATCHES "scene region ([0-9]+),([0-9]+) ([0-9]+)x([0-9]+)")
    list(PREPEND check_args --region "${CMAKE_MATCH_1},${CMAKE_MATCH_2},${CMAKE_MATCH_3},${CMAKE_MATCH_4}")
  endif()
  execute_process(COMMAND ${CHECK} ${OUT} ${check_args} RESULT_VARIABLE rc OUTPUT_VARIABLE check_out)
  message("${check_out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the screenshot ${OUT} does not show what it should (${CHECK_ARGS})")
  endif()
endif()
if(REOPEN)
  set(viewer_args ${REOPEN} --frames 2)
  run_viewer()
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "unfurl-viewer could not open its own export ${REOPEN} (exit ${rc})")
  endif()
endif()
