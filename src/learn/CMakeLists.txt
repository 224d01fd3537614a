# fs_learn: snapshot data, modular schemes, MLP + Levenberg-Marquardt training, weight files, inference,
# the Delaunay baseline and the HELIOS formation-file importer.
fs_library(fs_learn
  SOURCES atomic_file.cpp snapshot_table.cpp mlp.cpp lm_trainer.cpp simd_kernels.cpp simd_infer_kernels.cpp scheme.cpp formation_weights.cpp
          formation_model.cpp formation_eval.cpp formation_trainer.cpp delaunay_formation.cpp helios_import.cpp train_app.cpp
          rcg_import.cpp snapshot_editor.cpp model_select.cpp knn_formation.cpp compare_app.cpp
          simd_train_kernels.cpp
  DEPS fs_sim fs_assign Eigen3::Eigen Boost::boost nlohmann_json::nlohmann_json ZLIB::ZLIB opencv::core opencv::imgproc Threads::Threads)
