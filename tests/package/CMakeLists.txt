# find_package(GranOO) from an outside project, against the build tree and an install tree.
add_test(NAME package.build_tree
  COMMAND ${CMAKE_COMMAND} -DGRANOO_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK=${CMAKE_CURRENT_BINARY_DIR}/build_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
add_test(NAME package.install_tree
  COMMAND ${CMAKE_COMMAND} -DINSTALL_FROM=${PROJECT_BINARY_DIR}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
