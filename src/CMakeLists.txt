# Modules, dependencies flowing one way:
#   common <- math <- fem <- {track, multibody, contact} <- cosim <- io <- results <- analyses <- cli
#   common <- schema (declared file schemas, YAML, CSV) <- io           (model files into specs)
#   common <- math <- assessment (post-processing: EN 12299, EN 14363) <- results
#   cosim <- calculix (the independent FE reference) <- cli
add_subdirectory(common)
add_subdirectory(math)
add_subdirectory(assessment)
add_subdirectory(fem)
add_subdirectory(track)
add_subdirectory(multibody)
add_subdirectory(contact)
add_subdirectory(cosim)
add_subdirectory(schema)
add_subdirectory(io)
add_subdirectory(results)
add_subdirectory(calculix)
add_subdirectory(analyses)
add_subdirectory(cli)
