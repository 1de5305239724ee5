# The verdicts on a paper's claims (`secular verify`, and the claims of `secular paper`): one file
# per family of claim kinds, the reports, and the one verification session both commands run
# (verify_session.h). A stage of its own above the study: it judges each claims file against
# the study of its spec and asks the study's certification; nothing below it names it.
file(GLOB SECULAR_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(secular_verify STATIC ${SECULAR_VERIFY_SOURCES})
target_include_directories(secular_verify PUBLIC ${SECULAR_INCLUDE_DIRS})
target_link_libraries(secular_verify PUBLIC secular_study)
target_compile_options(secular_verify PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_verify)
