# Thin mains: option parsing and error reporting only; the work is in the libraries.
fs_app(fs_server fs_server.cpp fs_server_lib CLI11::CLI11 spdlog::spdlog)
fs_app(fs_player fs_player.cpp fs_agent CLI11::CLI11 spdlog::spdlog)
fs_app(fs_train  fs_train.cpp  fs_learn CLI11::CLI11 spdlog::spdlog)
fs_app(fs_tune   fs_tune.cpp   fs_scenario fs_assign CLI11::CLI11 spdlog::spdlog)
fs_app(fs_agreement fs_agreement.cpp fs_scenario CLI11::CLI11)
fs_app(fs_eval   fs_eval.cpp   fs_eval_lib fs_learn fs_viz CLI11::CLI11 spdlog::spdlog)
fs_app(fs_edit   fs_edit.cpp   fs_learn fs_viz CLI11::CLI11 spdlog::spdlog)
fs_app(fs_view   fs_view.cpp   fs_viz CLI11::CLI11 spdlog::spdlog)
