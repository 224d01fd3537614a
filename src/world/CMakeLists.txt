fs_library(fs_world SOURCES game_mode.cpp localization.cpp world_model.cpp rcss_adapter.cpp DEPS fs_rcss Eigen3::Eigen)
