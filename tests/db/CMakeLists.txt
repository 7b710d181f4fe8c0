# db tests: real SQLite files in temporary folders.
set(_db_common db_test_util.h)
foreach(t migrations accounts password_storage access_control audit_log attempt_recorder concurrency
          backup_restore trainee_data log_file)
    microsim_add_test(tst_${t} SOURCES tst_${t}.cpp ${_db_common} LIBS db LABEL db)
endforeach()

# A child process that records an attempt until it is killed (crash-safety test).
add_executable(db_crash_writer db_crash_writer.cpp)
target_link_libraries(db_crash_writer PRIVATE db)
microsim_target_defaults(db_crash_writer)
microsim_add_test(tst_crash_safety SOURCES tst_crash_safety.cpp ${_db_common} LIBS db LABEL db)
add_dependencies(tst_crash_safety db_crash_writer)

# The administration commands of microsim-cli, run as a user would.
microsim_add_test(tst_db_cli SOURCES tst_db_cli.cpp ${_db_common} LIBS db LABEL db)
add_dependencies(tst_db_cli microsim-cli)
