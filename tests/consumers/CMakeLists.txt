# The exports opened by their real consumers (issue 38): Khronos glTF-Validator, Blender's glTF and BVH importers,
# and our own glTF reader, on the rigs of the bundled example and of the wolf (make_rigs.sh, a ctest fixture run
# once). A consumer that is not installed makes its test skip with a message (exit 77); scripts/install-deps.sh
# installs them all. Label `consumers`: `ctest -L consumers` runs them alone.
set(HSKEL_CONSUMERS_DIR ${CMAKE_BINARY_DIR}/consumers)
set(HSKEL_CONSUMERS_SRC ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME consumers.make_rigs
         COMMAND bash ${HSKEL_CONSUMERS_SRC}/make_rigs.sh $<TARGET_FILE:hskel_cli> ${HSKEL_CONSUMERS_DIR}
                 ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties(consumers.make_rigs PROPERTIES FIXTURES_SETUP hskel_rigs LABELS consumers TIMEOUT 1800)

add_test(NAME consumers.gltf_validator
         COMMAND bash ${HSKEL_CONSUMERS_SRC}/gltf_validator.sh ${HSKEL_CONSUMERS_DIR} ${CMAKE_BINARY_DIR}/node)
add_test(NAME consumers.blender COMMAND bash ${HSKEL_CONSUMERS_SRC}/blender.sh ${HSKEL_CONSUMERS_DIR})
add_test(NAME consumers.own_reader
         COMMAND bash ${HSKEL_CONSUMERS_SRC}/own_reader.sh $<TARGET_FILE:hskel_cli> ${HSKEL_CONSUMERS_DIR})
set_tests_properties(consumers.gltf_validator consumers.blender consumers.own_reader PROPERTIES
                     FIXTURES_REQUIRED hskel_rigs SKIP_RETURN_CODE 77 LABELS consumers TIMEOUT 900)
