// Reading a study's keys through the schema (study/study_schema.hpp): each reader takes the key's range and
// choices from its schema entry, and checks that the caller's default is the one the schema documents, so
// the loader, the study-key reference and the bounds test read one table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "study/study_schema.hpp"
#include "study/toml_reader.hpp"

namespace whirl::schema {

using toml_reader::Section;

// The keys the schema lists for the table `s` reads; the first other key is the error.
void allow(const Section& s);

// The range the reader checks: the schema's, but for a key the model checks (validate() words its bound).
toml_reader::Range reader_range(const StudyKey& k);

double number(const Section& s, std::string_view k, double fallback);
double required_number(const Section& s, std::string_view k, const std::string& why);
double to_number(const Section& s, const toml::node* n, const std::string& key);  // an array element
int integer(const Section& s, std::string_view k, int fallback);
int to_integer(const Section& s, const toml::node* n, const std::string& key);
bool boolean(const Section& s, std::string_view k, bool fallback);
std::string choice(const Section& s, std::string_view k, std::string fallback);
std::string to_choice(const Section& s, const toml::node* n, const std::string& key);
std::vector<std::string> choices(const Section& s, std::string_view k, std::vector<std::string> fallback,
                                 bool non_empty);

}  // namespace whirl::schema
