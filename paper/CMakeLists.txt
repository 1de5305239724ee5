# The paper's wing: its report (`secular paper`), its figure drivers and its equations typed by
# hand. It stands on the library (secular_verify, secular_study and below); the library never on it.
file(GLOB SECULAR_PAPER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/figures/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/handwritten/*.cpp)
add_library(secular_paper STATIC ${SECULAR_PAPER_SOURCES})
target_include_directories(secular_paper PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(secular_paper PUBLIC secular_verify secular_study)
target_compile_options(secular_paper PRIVATE ${SECULAR_WARNINGS})
