#include "validation/consensus.hpp"

#include "core/engine_names.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

namespace tramp {

std::optional<double> absolute_tolerance(const CheckResult& check) {
    if (check.spec.kind == CheckKind::max) return std::nullopt;
    if (check.spec.kind == CheckKind::abs) return check.spec.tolerance;
    if (!check.reference_value) return std::nullopt;
    return check.spec.tolerance * std::abs(*check.reference_value);
}

std::optional<double> value_of(const CheckResult& check, const std::string& source) {
    if (check.spec.candidate == source) return check.candidate_value;
    if (check.spec.reference == source && !check.spec.stated) return check.reference_value;
    return std::nullopt;
}

bool compares_sources(const CheckResult& check) {
    return (check.status == CheckStatus::pass || check.status == CheckStatus::fail) && !check.spec.stated &&
        check.reference_value && check.candidate_value;
}

namespace {

enum class Relation { unknown, agree, disagree };

// The sources the checks compare, in core/engine_names.hpp's kLineages order, and how each pair
// relates: by a check between them, else through a third source (docs/metrics.md#diagnosis).
class Agreement {
public:
    explicit Agreement(const std::vector<const CheckResult*>& checks) : checks_(checks) {
        std::set<std::string> named;
        for (const auto* c : checks_)
            if (compares_sources(*c)) named.insert({c->spec.reference, c->spec.candidate});
        for (const Lineage& l : kLineages)
            if (named.count(std::string(l.source))) sources_.emplace_back(l.source);
        const std::size_t n = sources_.size();
        relation_.assign(n, std::vector<Relation>(n, Relation::unknown));
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a + 1; b < n; ++b) relation_[a][b] = relation_[b][a] = relate(a, b);
    }
    const std::vector<std::string>& sources() const { return sources_; }
    Relation between(std::size_t a, std::size_t b) const { return relation_[a][b]; }
    // A source that disagrees with none takes no side: each of its values is within its
    // tolerance of every source it is related to (a truth held to the model's step error beside
    // two engines at round-off), or related to none, so it cannot say which of two that disagree
    // moved, and it weighs on neither side.
    bool no_witness(std::size_t c) const {
        for (std::size_t a = 0; a < sources_.size(); ++a)
            if (a != c && between(c, a) == Relation::disagree) return false;
        return true;
    }

private:
    bool links(const CheckResult& c, std::size_t a, std::size_t b) const {
        return compares_sources(c) &&
            ((c.spec.reference == sources_[a] && c.spec.candidate == sources_[b]) ||
             (c.spec.reference == sources_[b] && c.spec.candidate == sources_[a]));
    }
    // Direct checks decide; without one, a metric both relate to a third source through a check
    // compares their values within the two checks' tolerances added (the triangle inequality: two
    // values within their tolerances of one third are at most that far apart).
    Relation relate(std::size_t a, std::size_t b) const {
        Relation direct = Relation::unknown;
        for (const auto* c : checks_)
            if (links(*c, a, b)) {
                if (c->status == CheckStatus::fail) return Relation::disagree;
                direct = Relation::agree;
            }
        if (direct != Relation::unknown) return direct;
        Relation through = Relation::unknown;
        for (std::size_t third = 0; third < sources_.size(); ++third) {
            if (third == a || third == b) continue;
            for (const auto* x : checks_)
                for (const auto* y : checks_) {
                    if (!links(*x, a, third) || !links(*y, b, third) || x->spec.metric != y->spec.metric) continue;
                    const auto tx = absolute_tolerance(*x), ty = absolute_tolerance(*y);
                    if (!tx || !ty) continue;
                    const double apart = std::abs(*value_of(*x, sources_[a]) - *value_of(*y, sources_[b]));
                    if (!(apart <= *tx + *ty)) return Relation::disagree;
                    through = Relation::agree;
                }
        }
        return through;
    }
    const std::vector<const CheckResult*>& checks_;
    std::vector<std::string> sources_;
    std::vector<std::vector<Relation>> relation_;
};

using Members = unsigned;

// No two members disagree, and (when `joined`) agreement joins them all.
bool coherent(const Agreement& g, Members m, bool joined) {
    const std::size_t n = g.sources().size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            if ((m >> a & 1) && (m >> b & 1) && g.between(a, b) == Relation::disagree) return false;
    if (!joined) return true;
    Members reached = m & (~m + 1);  // the lowest member
    for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
                if ((reached >> a & 1) && (m >> b & 1) && !(reached >> b & 1) && g.between(a, b) == Relation::agree) {
                    reached |= 1u << b;
                    grew = true;
                }
    }
    return reached == m;
}

// How much a consensus weighs: the codes of its members (kLineages), a study's not counted.
std::pair<int, int> weight(const Agreement& g, Members m) {
    std::set<std::string_view> codes;
    for (std::size_t a = 0; a < g.sources().size(); ++a)
        if ((m >> a & 1) && !lineage_of(g.sources()[a])->study) codes.insert(lineage_of(g.sources()[a])->code);
    return {static_cast<int>(codes.size()), std::popcount(m)};
}

// The heaviest coherent set of witnesses, when one is; a tie goes to the only one without a planted
// engine, else there is no consensus.
std::optional<Members> heaviest(const Agreement& g, const std::vector<std::string>& planted, bool joined) {
    std::vector<Members> best;
    std::pair<int, int> most{0, 0};
    Members witnesses = 0;
    for (std::size_t a = 0; a < g.sources().size(); ++a)
        if (!g.no_witness(a)) witnesses |= 1u << a;
    for (Members m = 1; m < (1u << g.sources().size()); ++m) {
        if ((m & ~witnesses) || !coherent(g, m, joined)) continue;
        const auto w = weight(g, m);
        if (w > most) best.clear(), most = w;
        if (w == most) best.push_back(m);
    }
    const auto holds_planted = [&](Members m) {
        for (std::size_t a = 0; a < g.sources().size(); ++a)
            if ((m >> a & 1) && std::count(planted.begin(), planted.end(), g.sources()[a])) return true;
        return false;
    };
    if (best.size() > 1) std::erase_if(best, holds_planted);
    if (best.size() != 1) return std::nullopt;
    return best.front();
}

// The candidates of failed checks against a stated figure, a hand-derived value no engine votes on.
std::vector<std::string> against_stated(const std::vector<const CheckResult*>& checks) {
    std::vector<std::string> names;
    for (const Lineage& l : kLineages)
        for (const auto* c : checks)
            if (c->spec.stated && c->status == CheckStatus::fail && c->spec.candidate == l.source) {
                names.emplace_back(l.source);
                break;
            }
    return names;
}

// The checks on the metrics some check between two sources failed on: the witnesses of a
// disagreement are the sources that have values there. A source that agrees with another on
// other metrics vouches for nothing here (exact solves statics: it cannot speak for a bounce).
std::vector<const CheckResult*> on_disputed_metrics(const std::vector<const CheckResult*>& checks) {
    std::set<std::string> disputed;
    for (const auto* c : checks)
        if (compares_sources(*c) && c->status == CheckStatus::fail) disputed.insert(c->spec.metric);
    std::vector<const CheckResult*> witnesses;
    for (const auto* c : checks)
        if (disputed.count(c->spec.metric)) witnesses.push_back(c);
    return witnesses;
}

}  // namespace

Consensus find_consensus(const std::vector<const CheckResult*>& all_checks, const std::vector<std::string>& planted) {
    const auto checks = on_disputed_metrics(all_checks);
    const Agreement g(checks);
    const std::size_t n = g.sources().size();
    // Sources joined by agreement first; when they leave no consensus, sources that no check sets
    // apart (each may have failed only against the same one: exact on the sag, bullet on the
    // bounce, both against the model).
    auto members = heaviest(g, planted, true);
    if (!members) members = heaviest(g, planted, false);
    const auto member = [&](std::size_t b) { return members && (*members >> b & 1); };
    std::vector<bool> suspect(n, false);
    const auto disputes = [&](std::size_t a, const auto& with) {
        for (std::size_t b = 0; b < n; ++b)
            if (with(b) && g.between(a, b) == Relation::disagree) return true;
        return false;
    };
    for (std::size_t a = 0; a < n; ++a) suspect[a] = members && !member(a) && disputes(a, member);
    Consensus c;
    for (std::size_t a = 0; a < n; ++a) {
        const std::string& name = g.sources()[a];
        if (member(a)) c.agrees.push_back(name);
        if (suspect[a]) c.suspect.push_back(name);
        const bool disagreeing = members ? member(a) && disputes(a, [&](std::size_t b) { return suspect[b]; })
                                         : disputes(a, [](std::size_t) { return true; });
        if (disagreeing) c.disagrees.push_back(name);
    }
    if (c.suspect.empty()) c.suspect = against_stated(all_checks);
    return c;
}

}  // namespace tramp
