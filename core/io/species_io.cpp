#include "io/species_io.h"

#include <exception>

#include "io/read_text_file.h"
#include "io/json_reader.h"

namespace seedwood::core {

Expected<SpeciesParams> parseSpecies(std::string_view text, std::string_view fileName) {
  return readSpeciesText(text, fileName, nullptr);  // io/json_reader.h
}

Expected<SpeciesParams> loadSpeciesFile(const std::string& path) {
  Expected<std::string> text = readTextFile(path, kMaxSpeciesFileBytes);
  if (!text) return Expected<SpeciesParams>::failure(text.errors());
  return parseSpecies(text.value(), path);
}

std::string writeSpecies(const SpeciesParams& s) { return dumpCanonicalJson(speciesToJson(s, true)); }

}  // namespace seedwood::core
