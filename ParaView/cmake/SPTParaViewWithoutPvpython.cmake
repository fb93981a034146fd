# Debian 12 ships pvpython, its Python modules and the wrapping hierarchy
# files of ParaView's VTK in python3-paraview, which
# conflicts with python3-vtk9 (the VTK 9.1 Python that the main build needs),
# so scripts/test-paraview unpacks python3-paraview into the build tree instead
# of installing it. ParaView's CMake package still names those files in three
# of its exported target sets and refuses to load when they are missing. The
# plugin uses none of those targets; when a set's files are missing, its targets
# are declared here first, as empty imported targets, and the exported file
# then skips them (it returns early when all of its targets already exist).
function (spt_declare_missing_paraview_targets paraview_dir)
  # <prefix>/lib/<arch>/cmake/paraview-X.Y -> <prefix>
  get_filename_component(_spt_prefix "${paraview_dir}/../../../.." ABSOLUTE)
  foreach (_spt_set IN ITEMS vtk/VTKPython ParaViewPython ParaViewTools)
    set(_spt_main "${paraview_dir}/${_spt_set}-targets.cmake")
    if (NOT EXISTS "${_spt_main}")
      continue ()
    endif ()
    # The files the set's configurations name ("${_IMPORT_PREFIX}/...").
    file(GLOB _spt_config_files "${paraview_dir}/${_spt_set}-targets-*.cmake")
    set(_spt_missing "")
    foreach (_spt_config_file IN LISTS _spt_config_files)
      file(STRINGS "${_spt_config_file}" _spt_lines REGEX "_cmake_import_check_files_for_")
      foreach (_spt_line IN LISTS _spt_lines)
        string(REGEX MATCH "\\\${_IMPORT_PREFIX}([^\"]*)\"" _spt_match "${_spt_line}")
        if (_spt_match AND NOT EXISTS "${_spt_prefix}${CMAKE_MATCH_1}")
          set(_spt_missing "${_spt_prefix}${CMAKE_MATCH_1}")
        endif ()
      endforeach ()
    endforeach ()
    if (NOT _spt_missing)
      continue ()
    endif ()
    file(STRINGS "${_spt_main}" _spt_items REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
    string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" _spt_items "${_spt_items}")
    separate_arguments(_spt_targets UNIX_COMMAND "${_spt_items}")
    foreach (_spt_target IN LISTS _spt_targets)
      if (NOT TARGET "${_spt_target}")
        add_library("${_spt_target}" INTERFACE IMPORTED)
      endif ()
    endforeach ()
    list(LENGTH _spt_targets _spt_count)
    message(STATUS "ParaView: ${_spt_set} names files that are not installed "
      "(e.g. ${_spt_missing}: python3-paraview is not installed); "
      "its ${_spt_count} targets are declared empty (the plugin needs none of them)")
  endforeach ()
endfunction ()

if (NOT ParaView_DIR)
  find_path(ParaView_DIR
    NAMES paraview-config.cmake
    PATH_SUFFIXES
      "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11"
      "lib/cmake/paraview-5.11"
    DOC "Folder holding ParaView's paraview-config.cmake")
endif ()
if (ParaView_DIR)
  spt_declare_missing_paraview_targets("${ParaView_DIR}")
endif ()

# The wrapping hierarchies of ParaView's modules (which the client-server
# wrapping of the plugin's modules reads) are in python3-paraview too: where
# they are not installed, point the imported modules at the unpacked copy in
# SPT_PARAVIEW_PYTHON_ROOT. Call after find_package(ParaView).
set(SPT_PARAVIEW_PYTHON_ROOT "${CMAKE_BINARY_DIR}/python3-paraview"
  CACHE PATH "Where python3-paraview is unpacked when it is not installed (dpkg-deb -x)")
function (spt_redirect_missing_paraview_hierarchies)
  get_property(_spt_targets DIRECTORY PROPERTY IMPORTED_TARGETS)
  set(_spt_redirected 0)
  foreach (_spt_target IN LISTS _spt_targets)
    get_property(_spt_hierarchy TARGET "${_spt_target}" PROPERTY INTERFACE_vtk_module_hierarchy)
    if (NOT _spt_hierarchy OR EXISTS "${_spt_hierarchy}")
      continue ()
    endif ()
    set(_spt_copy "${SPT_PARAVIEW_PYTHON_ROOT}${_spt_hierarchy}")
    if (NOT EXISTS "${_spt_copy}")
      message(FATAL_ERROR "The wrapping hierarchy of ${_spt_target} is neither at "
        "${_spt_hierarchy} nor at ${_spt_copy}: install python3-paraview, or unpack it "
        "there (apt-get download python3-paraview; dpkg-deb -x python3-paraview_*.deb "
        "${SPT_PARAVIEW_PYTHON_ROOT}), as scripts/test-paraview does.")
    endif ()
    set_property(TARGET "${_spt_target}" PROPERTY INTERFACE_vtk_module_hierarchy "${_spt_copy}")
    math(EXPR _spt_redirected "${_spt_redirected} + 1")
  endforeach ()
  if (_spt_redirected)
    message(STATUS "ParaView: wrapping hierarchies of ${_spt_redirected} modules read from "
      "${SPT_PARAVIEW_PYTHON_ROOT}")
  endif ()
endfunction ()
