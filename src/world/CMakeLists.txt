fs_library(fs_world SOURCES game_mode.cpp localization.cpp world_model.cpp DEPS Eigen3::Eigen)
