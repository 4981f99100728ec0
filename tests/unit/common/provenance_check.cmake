# Provenance check of the source tree:
#  1. no file cites a document that is not in the repository: the check looks for the file
#     names of two external reference notes and for paths into a sibling "shared" folder;
#  2. every citation `docs/reference/<page>.md §N` (also `§N.M`, ranges `§N–M` and lists
#     `§N, §M`) names a page that exists and a heading with that section number; inside
#     docs/reference/ a bare `<page>.md §N` is checked the same way.
#
# Usage: cmake -DSOURCE_DIR=<tree> -P provenance_check.cmake
# Scans every file under SOURCE_DIR except .git, folders named build* (at any depth) and the
# run outputs results/ and out/ at the top (git-ignored; a study run puts GiBs of model cache
# there). Exit status non-zero, with one line per problem (file:line, what, why), on failure.
cmake_minimum_required(VERSION 3.16)

if(NOT DEFINED SOURCE_DIR OR NOT IS_DIRECTORY "${SOURCE_DIR}")
  message(FATAL_ERROR "provenance: SOURCE_DIR='${SOURCE_DIR}' is not a folder")
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)

# Tokens that point outside the repository. Written with [..] so this file does not match
# itself.
set(outside_regex "VALIDATION[_]DATA|PAPER[_]MODEL|[.][.]/shared|shared/reference[/]")
set(section "[0-9][0-9.]*(–[0-9][0-9.]*)?")
set(cite_tail "`? §${section}((,| and) §${section})*")
set(cite_regex "docs/reference/([A-Za-z0-9_-]+[.]md)(${cite_tail})?")
set(bare_cite_regex "([A-Za-z0-9_-]+[.]md)${cite_tail}")

# --- the files ---------------------------------------------------------------------------
file(GLOB top LIST_DIRECTORIES true RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*" "${SOURCE_DIR}/.*")
set(files "")
foreach(entry IN LISTS top)
  if(entry MATCHES "^(\\.git|build[^/]*|results|out)$")
    continue()
  endif()
  if(IS_DIRECTORY "${SOURCE_DIR}/${entry}")
    file(GLOB_RECURSE below LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}"
         "${SOURCE_DIR}/${entry}/*")
    foreach(f IN LISTS below)
      if(NOT f MATCHES "(^|/)build[^/]*/")
        list(APPEND files "${f}")
      endif()
    endforeach()
  else()
    list(APPEND files "${entry}")
  endif()
endforeach()

set(problems 0)
set(citations 0)

# Line number of the first occurrence of `text` in file `rel` (1 if not found).
function(line_of rel text out)
  file(READ "${SOURCE_DIR}/${rel}" content)
  string(FIND "${content}" "${text}" pos)
  set(n 1)
  if(pos GREATER 0)
    string(SUBSTRING "${content}" 0 ${pos} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines n)
    math(EXPR n "${n} + 1")
  endif()
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# Checks one citation `match` (page plus its section list) found in `rel`; counts problems.
function(check_citation rel text page match)
  set(page_file "${SOURCE_DIR}/docs/reference/${page}")
  math(EXPR c "${citations} + 1")
  set(citations ${c} PARENT_SCOPE)
  if(NOT EXISTS "${page_file}")
    line_of("${rel}" "${text}" n)
    message("provenance: ${rel}:${n}: cites docs/reference/${page}, which does not exist")
    math(EXPR p "${problems} + 1")
    set(problems ${p} PARENT_SCOPE)
    return()
  endif()
  string(REGEX MATCHALL "(§|–)[0-9][0-9.]*" numbers "${match}")
  if(numbers)
    file(STRINGS "${page_file}" headings ENCODING UTF-8 REGEX "^#+ [0-9]")
  endif()
  foreach(number IN LISTS numbers)
    string(REGEX REPLACE "^(§|–)" "" number "${number}")
    string(REGEX REPLACE "[.]+$" "" number "${number}")
    string(REPLACE "." "[.]" pattern "${number}")
    set(found FALSE)
    foreach(h IN LISTS headings)
      if(h MATCHES "^#+ ${pattern}[.]? ")
        set(found TRUE)
        break()
      endif()
    endforeach()
    if(NOT found)
      line_of("${rel}" "${text}" n)
      message("provenance: ${rel}:${n}: cites ${page} §${number}, but docs/reference/${page} "
              "has no heading numbered ${number}")
      math(EXPR p "${problems} + 1")
      set(problems ${p} PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

foreach(rel IN LISTS files)
  set(in_reference FALSE)
  if(rel MATCHES "^docs/reference/[^/]+[.]md$")
    set(in_reference TRUE)
  endif()
  file(STRINGS "${SOURCE_DIR}/${rel}" lines ENCODING UTF-8
       REGEX "${outside_regex}|[.]md`? §|docs/reference/")
  foreach(text IN LISTS lines)
    string(REGEX MATCHALL "${outside_regex}" outside "${text}")
    if(outside)
      list(JOIN outside "', '" outside)
      line_of("${rel}" "${text}" n)
      message("provenance: ${rel}:${n}: names '${outside}', outside the repository; "
              "cite docs/reference/ or the published source instead")
      math(EXPR problems "${problems} + 1")
    endif()
    string(REGEX MATCHALL "${cite_regex}" cites "${text}")
    foreach(match IN LISTS cites)
      string(REGEX MATCH "^docs/reference/([A-Za-z0-9_-]+[.]md)" _ "${match}")
      check_citation("${rel}" "${text}" "${CMAKE_MATCH_1}" "${match}")
    endforeach()
    if(in_reference)
      # Bare `<page>.md §N` inside the reference pages; those already prefixed were checked.
      string(REGEX REPLACE "${cite_regex}" "" rest "${text}")
      string(REGEX MATCHALL "${bare_cite_regex}" cites "${rest}")
      foreach(match IN LISTS cites)
        string(REGEX MATCH "^([A-Za-z0-9_-]+[.]md)" _ "${match}")
        check_citation("${rel}" "${text}" "${CMAKE_MATCH_1}" "${match}")
      endforeach()
    endif()
  endforeach()
endforeach()

list(LENGTH files file_count)
if(problems GREATER 0)
  message(FATAL_ERROR "provenance: ${problems} problem(s) in ${file_count} files")
endif()
message(STATUS "provenance: ${file_count} files, ${citations} citations of docs/reference checked")
