# prosodb::dsp: signal processing on spans of samples (FFTW private).
prosodb_layer_sources(dsp_sources .)
if(dsp_sources)
  add_library(prosodb_dsp STATIC ${dsp_sources})
  target_link_libraries(prosodb_dsp PUBLIC prosodb::schema PRIVATE PkgConfig::FFTW fmt::fmt prosodb_warnings)
  target_include_directories(prosodb_dsp PUBLIC ${PROJECT_SOURCE_DIR})
else()
  # No sources yet: an interface target keeps the layer's name and rules in place.
  add_library(prosodb_dsp INTERFACE)
  target_link_libraries(prosodb_dsp INTERFACE prosodb::schema)
endif()
add_library(prosodb::dsp ALIAS prosodb_dsp)
