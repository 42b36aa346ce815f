# Documentation checks: the repository documents itself, and summary.json matches its published schema.
add_test(NAME Docs.NoReferencesOutsideTheRepository
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/references_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.NoReferencesOutsideTheRepository PROPERTIES SKIP_RETURN_CODE 77)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Docs.SummaryJsonValidatesAgainstTheSchema
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/summary_schema_test.py $<TARGET_FILE:whirl>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.SummaryJsonValidatesAgainstTheSchema PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The C++ layout is the checked-in .clang-format's (skipped without clang-format 14).
add_test(NAME Docs.SourcesAreLaidOutByClangFormat
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.SourcesAreLaidOutByClangFormat PROPERTIES SKIP_RETURN_CODE 77)

# The shipped CI workflows (docs/ci/*.yml): valid YAML, the documented gates, whirl commands that exist.
if(Python3_Interpreter_FOUND)
  add_test(NAME Docs.CiWorkflowsRunWhirlCommandsThatExist
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ci_workflows_test.py $<TARGET_FILE:whirl>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.CiWorkflowsRunWhirlCommandsThatExist PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The layers of docs/architecture.md: no #include goes up or sideways between src/ folders.
if(Python3_Interpreter_FOUND)
  add_test(NAME Docs.IncludesGoDownTheLayers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py ${PROJECT_SOURCE_DIR})
endif()

# scripts/mutate's --list mode on a fixture (tests/docs/mutate_fixture.cpp): every operator still finds its
# mutants, the sample is deterministic and a src/ file maps to its folder's test binary. Builds nothing.
if(Python3_Interpreter_FOUND)
  add_test(NAME Docs.MutateListsTheMutantsOfAFixture
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutate_test.py ${PROJECT_SOURCE_DIR})
endif()
