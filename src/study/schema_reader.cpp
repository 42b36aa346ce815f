#include "study/schema_reader.hpp"

#include <cmath>

#include "base/check.hpp"
#include "base/number_text.hpp"

namespace whirl::schema {

namespace {

const StudyKey& entry(const std::string& key, KeyType type) {
  const StudyKey& k = study_key(key);
  WHIRL_ASSERT(k.type == type, "the schema's type of " + key + " is not the one it is read as");
  return k;
}

// The schema documents the default; the code that reads the key must use that one.
void check_default(const StudyKey& k, double fallback) {
  WHIRL_ASSERT(std::isnan(k.value) || k.value == fallback, "the default of " + std::string(k.key) + " is " +
                                                               round_trip_text(fallback) + ", the schema says " +
                                                               round_trip_text(k.value));
}

}  // namespace

void allow(const Section& s) { s.allow(schema_children(schema_name(s.prefix()))); }

toml_reader::Range reader_range(const StudyKey& k) { return k.model_checked ? toml_reader::any_real : k.range; }

double number(const Section& s, std::string_view k, double fallback) {
  const StudyKey& e = entry(s.key(k), KeyType::number);
  check_default(e, fallback);
  return s.number(k, fallback, reader_range(e));
}

double required_number(const Section& s, std::string_view k, const std::string& why) {
  return s.required_number(k, why, reader_range(entry(s.key(k), KeyType::number)));
}

double to_number(const Section& s, const toml::node* n, const std::string& key) {
  return s.to_number(n, key, reader_range(entry(key, KeyType::number)));
}

int integer(const Section& s, std::string_view k, int fallback) {
  const StudyKey& e = entry(s.key(k), KeyType::integer);
  check_default(e, fallback);
  return s.integer(k, fallback, static_cast<long long>(e.range.lo), static_cast<long long>(e.range.hi));
}

int to_integer(const Section& s, const toml::node* n, const std::string& key) {
  const StudyKey& e = entry(key, KeyType::integer);
  return s.to_integer(n, key, static_cast<long long>(e.range.lo), static_cast<long long>(e.range.hi));
}

bool boolean(const Section& s, std::string_view k, bool fallback) {
  check_default(entry(s.key(k), KeyType::boolean), fallback ? 1.0 : 0.0);
  return s.boolean(k, fallback);
}

std::string choice(const Section& s, std::string_view k, std::string fallback) {
  const StudyKey& e = entry(s.key(k), KeyType::choice);
  return s.choice(k, std::move(fallback), schema_choices(e));
}

std::string to_choice(const Section& s, const toml::node* n, const std::string& key) {
  return s.to_choice(n, key, schema_choices(entry(key, KeyType::choice)));
}

std::vector<std::string> choices(const Section& s, std::string_view k, std::vector<std::string> fallback,
                                 bool non_empty) {
  const StudyKey& e = entry(s.key(k), KeyType::choices);
  return s.choices(k, std::move(fallback), schema_choices(e), non_empty);
}

}  // namespace whirl::schema
