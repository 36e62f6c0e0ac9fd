# glovectl record: the joint CSV it writes plays back through glovebridge --play
# and feeds glovectl fit and eval (the round trip, issue 13). The BVH output is
# read by three.js's BVHLoader in scripts/ci.d/40-web.sh (web/test/bvh.test.mjs).
if(GLOVEBRIDGE_HAVE_WEB AND TARGET glovectl)
  add_test(NAME record_round_trip
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.sh $<TARGET_FILE:glovectl>
            $<TARGET_FILE:glovebridge> ${PROJECT_SOURCE_DIR}/boards/sim.board
            ${GLOVEBRIDGE_SHARED_DIR}/data/west-hogan-r2g)
  if(TARGET glovebridge-emit)
    add_test(NAME record_from_readers
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/from_readers.sh $<TARGET_FILE:glovectl>
              $<TARGET_FILE:glovebridge-emit>)
  endif()
endif()
