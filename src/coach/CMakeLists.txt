# The online coach: heterogeneous player types per role, the coach's protocol loop (fs_coach).
fs_library(fs_coach_lib SOURCES type_choice.cpp coach_agent.cpp DEPS fs_rcss fs_agent)
