# crater_io: run archive (run.h5), VTU + PVD for ParaView, readers (run.h5, LAMMPS
# dumps), checkpoints. HDF5 through its C API; VTK only for the XML VTU writer/reader.
add_library(crater_io
  hdf5_file.cpp
  derived_attributes.cpp
  hdf5_archive_sink.cpp
  hdf5_archive_source.cpp
  open_snapshots.cpp
  checkpoint.cpp
  vtu_grid.cpp
  pvd_index.cpp
  paraview_state_script.cpp
  vtu_sink.cpp
  vtu_series.cpp
  lammps_dump_file.cpp
  lammps_snapshot_source.cpp
  output_sinks.cpp
  parallel_chunk_writer.cpp
  chunk_filters.cpp
)
find_package(ZLIB REQUIRED)   # chunks are deflated by crater itself (parallel_chunk_writer.cpp)
target_link_libraries(crater_io PUBLIC crater_sim HDF5::HDF5 VTK::CommonCore VTK::CommonDataModel VTK::IOXML PRIVATE ZLIB::ZLIB OpenMP::OpenMP_CXX)
