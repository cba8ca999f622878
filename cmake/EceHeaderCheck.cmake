# ece_header_check: every public header compiled on its own, so one that forgets an include fails.
# Each header gets a generated source that includes only it; the target links ece::core, so the
# headers are checked as compiled-library users see them (declarations), and each detail/*_impl
# header, being in the list too, checks the definitions a header-only user gets. -O0: only the
# front end matters here. Not part of `all`; scripts/test.sh and CI build it.
function(ece_add_header_check headers)
  set(sources)
  foreach(header IN LISTS headers)
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/include" "${header}")
    string(MAKE_C_IDENTIFIER "${rel}" id)
    set(source "${PROJECT_BINARY_DIR}/header_check/${id}.cpp")
    file(CONFIGURE OUTPUT "${source}" CONTENT "#include \"${rel}\"\n")
    list(APPEND sources "${source}")
  endforeach()
  add_library(ece_header_check OBJECT EXCLUDE_FROM_ALL ${sources})
  target_link_libraries(ece_header_check PRIVATE ece_core ece_warnings)
  target_compile_options(ece_header_check PRIVATE -O0 -g0)
endfunction()
