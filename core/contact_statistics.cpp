#include "core/contact_statistics.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdem {

namespace {

// Distinct neighbour pairs (i < j, as slots) with their contact multiplicity.
std::vector<std::pair<std::pair<std::size_t, std::size_t>, int>> body_pairs(
    const ContactList& contacts, const BodyIndex& bodies) {
  std::vector<std::pair<std::size_t, std::size_t>> keys;
  keys.reserve(contacts.size());
  for (const Contact& c : contacts) {
    if (c.body_p == c.body_q)
      throw std::invalid_argument("contact_statistics: contact of body " +
                                  std::to_string(c.body_p) + " with itself");
    std::size_t i = bodies.index_of(c.body_p), j = bodies.index_of(c.body_q);
    if (i > j) std::swap(i, j);
    keys.emplace_back(i, j);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, int>> pairs;
  for (const auto& k : keys) {
    if (!pairs.empty() && pairs.back().first == k)
      ++pairs.back().second;
    else
      pairs.push_back({k, 1});
  }
  return pairs;
}

}  // namespace

ContactStatistics contact_statistics(const ContactList& contacts, const BodyIndex& bodies) {
  ContactStatistics s;
  s.n_contacts = contacts.size();
  s.n_bodies = bodies.size();
  s.contacts_per_body.assign(bodies.size(), 0);
  const auto pairs = body_pairs(contacts, bodies);
  std::vector<int> neighbours(bodies.size(), 0);
  for (const auto& [key, multiplicity] : pairs) {
    s.contacts_per_body[key.first] += multiplicity;
    s.contacts_per_body[key.second] += multiplicity;
    ++neighbours[key.first];
    ++neighbours[key.second];
    if (multiplicity > 1) ++s.n_multi_contact_pairs;
  }
  s.n_pairs = pairs.size();
  if (s.n_pairs > 0)
    s.multi_contact_pair_fraction =
        static_cast<double>(s.n_multi_contact_pairs) / static_cast<double>(s.n_pairs);
  if (s.n_bodies > 0)
    s.coordination = 2.0 * static_cast<double>(s.n_contacts) / static_cast<double>(s.n_bodies);

  // Peel rattlers until every remaining body has at least two remaining neighbours.
  std::vector<std::vector<std::size_t>> adjacent(bodies.size());
  for (const auto& [key, multiplicity] : pairs) {
    adjacent[key.first].push_back(key.second);
    adjacent[key.second].push_back(key.first);
  }
  std::vector<bool> removed(bodies.size(), false);
  std::vector<std::size_t> to_remove;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (neighbours[i] < 2) {
      removed[i] = true;
      to_remove.push_back(i);
    }
  while (!to_remove.empty()) {
    const std::size_t i = to_remove.back();
    to_remove.pop_back();
    for (std::size_t j : adjacent[i]) {
      if (removed[j] || --neighbours[j] >= 2) continue;
      removed[j] = true;
      to_remove.push_back(j);
    }
  }
  std::size_t kept_contacts = 0;
  for (const auto& [key, multiplicity] : pairs)
    if (!removed[key.first] && !removed[key.second]) kept_contacts += multiplicity;
  s.n_rattlers = static_cast<std::size_t>(std::count(removed.begin(), removed.end(), true));
  const std::size_t kept_bodies = s.n_bodies - s.n_rattlers;
  if (kept_bodies > 0)
    s.mechanical_coordination =
        2.0 * static_cast<double>(kept_contacts) / static_cast<double>(kept_bodies);
  return s;
}

}  // namespace fdem
