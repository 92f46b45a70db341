# The radio's counters in the JSON report: the same bytes with -j 1 and -j 2 (timing
# aside), and honest on lossy links: every packet sent is delivered, lost or still in
# flight, and the share of motion-capture broadcasts lost is the profile's loss. A
# 64-drone fleet on radios of 16 with a bandwidth (packed motion capture, radios serving
# their drones in turn) runs over several partitions.
set(dir ${OUT_DIR}/radio_counters)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/shared.scn [=[
scenario "64 drones on radios of 16"
duration 3 s
seed 2
radio {
  latency uniform(low: 2 ms, high: 6 ms)
  loss 5 %
  bandwidth 2000 packets/s
  drones_per_radio 16
}
fleet cf = grid(rows: 8, cols: 8, spacing: 0.6 m)
at 0.5 s: cf.takeoff(height: 0.5 m, duration: 1.5 s)
expect apart: separation(cf) >= 0.45 m
]=])
foreach(j 1 2)
  execute_process(COMMAND ${CRAZYSIM} check ${SRC}/scenarios/radio/lossy_link.scn ${dir}/shared.scn
                          -j ${j} --quiet --json ${dir}/j${j}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check -j ${j}: exit ${rc}\n${out}\n${err}")
  endif()
  file(READ ${dir}/j${j}.json text)
  foreach(i 0 1)
    string(JSON text REMOVE "${text}" scenarios ${i} timing)
  endforeach()
  set(report${j} "${text}")
endforeach()
if(NOT report1 STREQUAL report2)
  message(FATAL_ERROR "the report differs between -j 1 and -j 2: ${dir}/j1.json, j2.json")
endif()
# Per scenario: uplink lost per mille of sent. Motion capture goes as packed broadcasts
# (lost outright, never retried), so the share lost is the profile's loss per attempt.
set(radio -1)
foreach(i 0 1)
  string(JSON file GET "${report1}" scenarios ${i} file)
  string(JSON drones LENGTH "${report1}" scenarios ${i} radio)
  math(EXPR last "${drones} - 1")
  set(sent 0)
  set(lost 0)
  foreach(k RANGE ${last})
    foreach(dir_name uplink downlink)
      string(JSON s GET "${report1}" scenarios ${i} radio ${k} ${dir_name} sent)
      string(JSON d GET "${report1}" scenarios ${i} radio ${k} ${dir_name} delivered)
      string(JSON l GET "${report1}" scenarios ${i} radio ${k} ${dir_name} lost)
      math(EXPR left "${s} - ${d} - ${l}")
      if(left LESS 0 OR left GREATER 20)
        message(FATAL_ERROR "${file} drone ${k} ${dir_name}: ${s} sent, ${d} delivered, ${l} lost")
      endif()
      if(dir_name STREQUAL "uplink")
        math(EXPR sent "${sent} + ${s}")
        math(EXPR lost "${lost} + ${l}")
      endif()
    endforeach()
  endforeach()
  math(EXPR permille "1000 * ${lost} / ${sent}")
  if(drones EQUAL 64)
    string(JSON radio GET "${report1}" scenarios ${i} radio 63 radio)
    set(low 43)  # 5 % loss; 153664 packets: sd 0.06 %
    set(high 57)
  else()
    set(low 90)  # 10 % loss; 6006 packets: sd 0.4 %
    set(high 115)
  endif()
  if(permille LESS low OR permille GREATER high)
    message(FATAL_ERROR "${file}: ${lost} of ${sent} uplink packets lost (${permille} per mille)")
  endif()
  message(STATUS "${file}: ${lost} of ${sent} uplink packets lost (${permille} per mille)")
endforeach()
if(NOT radio EQUAL 3)
  message(FATAL_ERROR "the 64th drone is on radio ${radio}, not 3 (radios of 16)")
endif()
