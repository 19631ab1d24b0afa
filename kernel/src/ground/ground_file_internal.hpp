#pragma once
// The ground-class file reader (ground_file.cpp) as the catalog (ground.cpp) uses it.
#include <filesystem>
#include <vector>

#include "runsafe/ground.hpp"

namespace runsafe {

constexpr const char* kIndexFile = "index.yaml";

// Reads <dir>/index.yaml if present (the classes and levels the directory does not contain).
void load_index(const std::filesystem::path& dir, std::vector<NotShipped>& classes,
                std::vector<NotShipped>& levels);
// One class file; `index_levels`: its directory's index levels if already read, else read here.
GroundClass load_class(const std::filesystem::path& file, const std::vector<NotShipped>* index_levels);

}  // namespace runsafe
