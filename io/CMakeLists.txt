# Output files, child processes and interruption (SIGINT, SIGTERM): the few things every
# command that writes files or runs another program shares, and the checks of what we load
# (io/digest.h: SHA-256 from OpenSSL's libcrypto; io/private_folder.h). POSIX.
file(GLOB SECULAR_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(secular_io STATIC ${SECULAR_IO_SOURCES})
target_include_directories(secular_io PUBLIC ${SECULAR_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(secular_io PUBLIC Threads::Threads OpenSSL::Crypto)
target_compile_options(secular_io PRIVATE ${SECULAR_WARNINGS})
secular_install_library(secular_io)
