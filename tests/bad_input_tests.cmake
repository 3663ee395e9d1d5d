# Hostile input, one test per class: a clear one-line error naming the file and the place, exit 2,
# never a crash or a hang. (Included from tests/CMakeLists.txt after cli_tests.cmake.)
set(HOSTILE ${CMAKE_CURRENT_BINARY_DIR}/hostile)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME bad_input.make_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_files.sh ${HOSTILE})
set_tests_properties(bad_input.make_files PROPERTIES FIXTURES_SETUP hostile_files)

function(bad_input name text)
  cli_test(bad.${name} 2 "${text}" render --size 32x32 --output ${OUT}/bad-${name}.png ${ARGN})
  set_tests_properties(cli.bad.${name} PROPERTIES FIXTURES_REQUIRED hostile_files TIMEOUT 30)
endfunction()

# The PNG written over the scene (a copy the fixture makes, so that a regression loses nothing).
cli_test(bad.output_is_the_scene 2 "--output ${HOSTILE}/scene_copy.json: is the scene being rendered"
         render --size 16x16 ${HOSTILE}/scene_copy.json --output ${HOSTILE}/scene_copy.json)
set_tests_properties(cli.bad.output_is_the_scene PROPERTIES FIXTURES_REQUIRED hostile_files)

# Scenes
bad_input(scene_wrong_type "wrong_type.json: objects[0].mesh.segments: must be an integer" ${SCENES}/wrong_type.json)
bad_input(scene_nan_number "nan_number.json:1:41: parse error" ${SCENES}/nan_number.json)
bad_input(scene_inf_string "inf_string.json: objects[0].material.shininess: must be a number" ${SCENES}/inf_string.json)
bad_input(scene_overflow "overflow_number.json:1:27: parse error" ${SCENES}/overflow_number.json)
bad_input(scene_negative_segments "negative_segments.json: objects[0].mesh.segments: must be >= 3" ${SCENES}/negative_segments.json)
bad_input(scene_zero_scale "zero_scale.json: objects[0].scale[1]: must not be zero" ${SCENES}/zero_scale.json)
bad_input(scene_huge_segments "huge_segments.json: objects[0].mesh.segments: too large: at most 4096" ${SCENES}/huge_segments.json)
bad_input(scene_is_directory "scenes: cannot read file" ${SCENES})
bad_input(scene_obj_is_directory "obj_is_directory.json: objects[0].mesh.file: ${SCENES}/.: is a directory, not an OBJ file" ${SCENES}/obj_is_directory.json)
# OBJ files
bad_input(obj_index_out_of_range "bad_index.obj:6: vertex index out of range" ${DATA}/bad_index.obj)
bad_input(obj_negative_index "negative_overflow_index.obj:4: vertex index out of range" ${DATA}/negative_overflow_index.obj)
bad_input(obj_short_face "two_vertex_face.obj:5: face needs at least 3 vertices, has 2" ${DATA}/two_vertex_face.obj)
bad_input(obj_nan "nan_coord.obj:2: vertex coordinate 'nan' is not finite" ${DATA}/nan_coord.obj)
bad_input(obj_word "word_coord.obj:2:" ${DATA}/word_coord.obj)
bad_input(obj_hex "hex_coord.obj:3: vertex coordinate '0x1p1' is not a number" ${DATA}/hex_coord.obj)
bad_input(obj_too_small "tiny_mesh.obj: its bounding sphere's radius is 7.07107e-21, outside 1e-6 to 1e6" ${DATA}/tiny_mesh.obj)
bad_input(obj_too_large "huge_mesh.obj: its bounding sphere's radius is 7.07107e+19, outside 1e-6 to 1e6" ${DATA}/huge_mesh.obj)
bad_input(obj_no_faces "no_faces.obj: no triangles" ${DATA}/no_faces.obj)
bad_input(obj_empty "empty.obj: no triangles" ${HOSTILE}/empty.obj)
bad_input(obj_binary "binary.obj:1: byte 0x00 is not ASCII or UTF-8 text, and the file has no faces" ${HOSTILE}/binary.obj)
bad_input(obj_latin1_no_faces "latin1.obj:2: byte 0xE9 is not ASCII or UTF-8 text" ${HOSTILE}/latin1.obj)
# A triangle in UTF-16 or UTF-32, told by its byte order mark or by its zero bytes.
foreach(encoding UTF-16BE UTF-16LE UTF-32BE UTF-32LE)
  bad_input(obj_${encoding}_marked "${encoding}-marked.obj: is ${encoding} text, not ASCII or UTF-8" ${HOSTILE}/${encoding}-marked.obj)
endforeach()
bad_input(obj_UTF-16LE_unmarked "UTF-16LE.obj: is UTF-16LE text, not ASCII or UTF-8" ${HOSTILE}/UTF-16LE.obj)
bad_input(obj_one_gib_line "huge_one_line.obj: too large" ${HOSTILE}/huge_one_line.obj)
bad_input(obj_long_line "long_line.obj:1: line longer than 64 KiB" ${HOSTILE}/long_line.obj)
bad_input(obj_directory "a_directory.obj: is a directory" ${HOSTILE}/a_directory.obj)
bad_input(obj_missing "no_such.obj: no such file" ${DATA}/no_such.obj)
