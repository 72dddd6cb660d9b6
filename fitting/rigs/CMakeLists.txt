# The shipped rig data (the default rig, the viseme targets): installed under share/prosodb/rigs,
# and copied to the same place in the build tree, so that build/<preset>/bin/prosodb finds
# ../share/prosodb/rigs exactly as an installed program does (app/platform/data_dir.h).
include(GNUInstallDirs)
set(rig_install_dir ${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME}/rigs)
file(GLOB rig_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
set(build_copies)
foreach(rig IN LISTS rig_files)
  get_filename_component(name ${rig} NAME)
  set(copy ${PROJECT_BINARY_DIR}/${rig_install_dir}/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${rig} ${copy} DEPENDS ${rig}
                     COMMENT "Copying rig ${name} into the build tree")
  list(APPEND build_copies ${copy})
endforeach()
add_custom_target(prosodb_rigs ALL DEPENDS ${build_copies})
# The pipeline derives its lookup path from this, so there is one place that says where rigs go.
set_target_properties(prosodb_rigs PROPERTIES PROSODB_INSTALL_DIR ${rig_install_dir})
install(FILES ${rig_files} DESTINATION ${rig_install_dir})
