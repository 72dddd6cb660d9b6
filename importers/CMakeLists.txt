prosodb_layer_sources(importers_sources .)
add_library(prosodb_importers STATIC ${importers_sources})
add_library(prosodb::importers ALIAS prosodb_importers)
target_include_directories(prosodb_importers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(prosodb_importers PUBLIC prosodb::schema
                      PRIVATE PkgConfig::SNDFILE OpenSSL::Crypto nlohmann_json::nlohmann_json fmt::fmt prosodb_warnings)
