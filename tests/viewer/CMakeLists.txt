# viewer: `sipline view DIR` and its page in a real browser (Debian's headless Chromium driven by
# puppeteer-core from the viewer's node_modules). Label `viewer`; registered outside the
# sanitizer build (tests/CMakeLists.txt), which does not bundle the page. Cases (view_test.cmake):
#   viewer_plan_kick / viewer_plan_planar   sipline plan writes the plans' files (fixtures)
#   viewer_view_kick / viewer_view_planar   sipline view writes DIR/view.html, the data embedded
#   viewer_browser_kick                     the kick's page: canvas drawn and moving with the
#                                           slider, rows and verdicts = certificate.json, the
#                                           samples inside the proven enclosures, screenshots
#   viewer_browser_planar                   an arm with a box, an STL mesh, a missing mesh and a
#                                           sphere: drawn, with a note naming the missing mesh
#   viewer_plan_contact, viewer_view_contact, viewer_browser_contact
#                                           a root contact and a point contact from mid-motion on
#                                           (tests/tools/data/planar_contact_pyramid.yaml): the ZMP
#                                           panel draws each support phase while it holds
#   viewer_missing_file                     no certificate.json / solution.json: exit 4, named
#   viewer_hash_mismatch                    a certificate of another problem, a changed problem
#                                           file, a malformed certificate: exit 4, refused
#   viewer_installed                        the installed sipline (tests/package's prefix) finds
#                                           its installed page, share/sipline/viewer
# Screenshots: build/tests/viewer/screenshots/*.png.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(shots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set(common -DSIPLINE=$<TARGET_FILE:sipline> -DWORK=${work})
set(problem_kick ${PROJECT_SOURCE_DIR}/tests/tools/data/kick_short.yaml)
set(problem_planar ${CMAKE_CURRENT_SOURCE_DIR}/data/planar_geometry.yaml)
set(problem_contact ${PROJECT_SOURCE_DIR}/tests/tools/data/planar_contact_pyramid.yaml)
foreach(plan kick planar contact)
  add_test(NAME viewer_plan_${plan}
           COMMAND ${CMAKE_COMMAND} ${common} -DCASE=plan -DPLAN=${plan} -DPROBLEM=${problem_${plan}}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/view_test.cmake)
  add_test(NAME viewer_view_${plan}
           COMMAND ${CMAKE_COMMAND} ${common} -DCASE=view -DPLAN=${plan} -P ${CMAKE_CURRENT_SOURCE_DIR}/view_test.cmake)
  set_tests_properties(viewer_plan_${plan} PROPERTIES FIXTURES_SETUP viewer_plan_${plan})
  set_tests_properties(viewer_view_${plan} PROPERTIES FIXTURES_REQUIRED viewer_plan_${plan}
                                                      FIXTURES_SETUP viewer_page_${plan})
  set_tests_properties(viewer_plan_${plan} viewer_view_${plan} PROPERTIES LABELS viewer TIMEOUT 300)
endforeach()
add_test(NAME viewer_browser_kick
         COMMAND ${SIPLINE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --node-modules ${SIPLINE_VIEWER_NODE_MODULES}
                 --page ${work}/kick/view.html --certificate ${work}/kick/certificate.json --shots ${shots})
add_test(NAME viewer_browser_planar
         COMMAND ${SIPLINE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --node-modules ${SIPLINE_VIEWER_NODE_MODULES}
                 --page ${work}/planar/view.html --certificate ${work}/planar/certificate.json --shots ${shots}
                 --expect-note "link2_missing.stl")
add_test(NAME viewer_browser_contact
         COMMAND ${SIPLINE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --node-modules ${SIPLINE_VIEWER_NODE_MODULES}
                 --page ${work}/contact/view.html --certificate ${work}/contact/certificate.json --shots ${shots})
foreach(plan kick planar contact)
  set_tests_properties(viewer_browser_${plan} PROPERTIES LABELS viewer TIMEOUT 300 FIXTURES_REQUIRED viewer_page_${plan}
                                                         RESOURCE_LOCK chromium)
endforeach()
foreach(case missing_file hash_mismatch)
  add_test(NAME viewer_${case}
           COMMAND ${CMAKE_COMMAND} ${common} -DCASE=${case} -DPLAN=planar -DPROBLEM=${problem_planar}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/view_test.cmake)
  set_tests_properties(viewer_${case} PROPERTIES LABELS viewer TIMEOUT 300 FIXTURES_REQUIRED viewer_plan_planar)
endforeach()
# The installed sipline, relocated: its page is found beside its bin/ (the prefix of tests/package).
add_test(NAME viewer_installed
         COMMAND ${CMAKE_COMMAND} -DSIPLINE=${CMAKE_BINARY_DIR}/package-prefix/bin/sipline -DWORK=${work}
                 -DCASE=installed -DPLAN=planar -P ${CMAKE_CURRENT_SOURCE_DIR}/view_test.cmake)
set_tests_properties(viewer_installed PROPERTIES LABELS "viewer;package" TIMEOUT 300
                                                 FIXTURES_REQUIRED "viewer_plan_planar;sipline_installed")
