# Shows that provenance_check.cmake can fail: runs it on a small tree written here with one
# problem of each kind (a name of a document outside the repository, a citation of a missing
# page, of a missing section, of a missing end of a range) and expects each to be reported by
# file and line; the same tree without them, and with the same problems inside folders the
# check skips (build*, .git), must pass.
# Usage: cmake -DCHECK_SCRIPT=<provenance_check.cmake> -DWORK_DIR=<scratch folder> -P this
cmake_minimum_required(VERSION 3.16)

set(tree "${WORK_DIR}/tree")
file(REMOVE_RECURSE "${tree}")
# Tokens assembled at run time so this file does not match the check itself.
string(CONCAT outside_token "PAPER" "_" "MODEL")
set(outside_name "${outside_token}.md")
string(CONCAT shared_token ".." "/shared")
set(outside_path "${shared_token}/reference/notes.md")
# Likewise the citations, so the check of the real tree does not see them.
string(CONCAT ref "docs" "/reference/")

file(WRITE "${tree}/${ref}page.md" "# Page\n\n## 1. First\n\n### 1.2 Second\n\n## 2. Third\n\n### 3.1 Below no section 3\n")
file(WRITE "${tree}/src/good.cpp"
     "// ${ref}page.md §1.2, ${ref}page.md §1–2 and `${ref}page.md` §2\n")
file(WRITE "${tree}/build-fuzz/skipped.cpp" "// ${ref}page.md §7 and ${outside_name}\n")
file(WRITE "${tree}/src/nested/build/skipped.cpp" "// ${ref}gone.md §1\n")
file(WRITE "${tree}/.git/skipped" "${outside_path}\n")

function(run_check expect_ok)
  execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${tree} -P "${CHECK_SCRIPT}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(log "${out}${err}")
  if(expect_ok AND NOT rc EQUAL 0)
    message(FATAL_ERROR "provenance self-test: a clean tree failed:\n${log}")
  endif()
  if(NOT expect_ok AND rc EQUAL 0)
    message(FATAL_ERROR "provenance self-test: a tree with problems passed:\n${log}")
  endif()
  if(log MATCHES "skipped|good[.]cpp")
    message(FATAL_ERROR "provenance self-test: a skipped or correct file was reported:\n${log}")
  endif()
  set(log "${log}" PARENT_SCOPE)
endfunction()

run_check(TRUE)

file(WRITE "${tree}/src/bad.cpp" "int x;\n// see ${outside_name}\n// ${ref}missing.md §1\n")
file(WRITE "${tree}/tools/bad.sh" "#\n#\n# ${ref}page.md §3 and ${ref}page.md §1.2–1.5\n# ${outside_path}\n")
file(WRITE "${tree}/${ref}other.md" "# Other\n\n## 1. Only\n\nSee `page.md §4`.\n")
run_check(FALSE)
foreach(expected
    "src/bad.cpp:2: names '${outside_token}'"
    "src/bad.cpp:3: cites ${ref}missing.md, which does not exist"
    "tools/bad.sh:3: cites page.md §3, but"
    "tools/bad.sh:3: cites page.md §1.5, but"
    "tools/bad.sh:4: names '${shared_token}'"
    "${ref}other.md:5: cites page.md §4, but")
  string(FIND "${log}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "provenance self-test: expected '${expected}' in:\n${log}")
  endif()
endforeach()
if(NOT log MATCHES "6 problem")
  message(FATAL_ERROR "provenance self-test: expected exactly 6 problems:\n${log}")
endif()
message(STATUS "provenance self-test: each kind of problem reported, skipped folders ignored")
