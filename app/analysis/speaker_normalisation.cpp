// app/analysis/speaker_normalisation.cpp: per-speaker statistics over a corpus and the formulas.
#include "app/analysis/speaker_normalisation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::analysis {

namespace {
constexpr double kNormNaN = std::numeric_limits<double>::quiet_NaN();
}

std::optional<Normalisation> parseNormalisation(std::string_view name) {
    if (name == "none") return Normalisation::kNone;
    if (name == "lobanov") return Normalisation::kLobanov;
    if (name == "nearey") return Normalisation::kNearey;
    if (name == "bark") return Normalisation::kBark;
    if (name == "semitones" || name == "st") return Normalisation::kSemitones;
    if (name == "z" || name == "zscore") return Normalisation::kZScore;
    return std::nullopt;
}

const char* normalisationName(Normalisation n) {
    switch (n) {
        case Normalisation::kNone:
            return "none";
        case Normalisation::kLobanov:
            return "lobanov";
        case Normalisation::kNearey:
            return "nearey";
        case Normalisation::kBark:
            return "bark";
        case Normalisation::kSemitones:
            return "semitones";
        case Normalisation::kZScore:
            return "z";
    }
    return "none";
}

std::string normalisedUnit(Normalisation n, const std::string& unit) {
    switch (n) {
        case Normalisation::kNone:
            return unit;
        case Normalisation::kLobanov:
        case Normalisation::kZScore:
            return "z";
        case Normalisation::kNearey:
            return "ln";
        case Normalisation::kBark:
            return "Bark";
        case Normalisation::kSemitones:
            return "st";
    }
    return unit;
}

double barkFromHz(double hz) {
    if (!std::isfinite(hz)) return kNormNaN;
    double z = 26.81 * hz / (1960.0 + hz) - 0.53;
    if (z < 2.0) z += 0.15 * (2.0 - z);
    if (z > 20.1) z += 0.22 * (z - 20.1);
    return z;
}

ColumnStatistics columnStatistics(std::span<const double> values) {
    ColumnStatistics s;
    double sum = 0.0, sumLog = 0.0;
    std::vector<double> positive;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        ++s.n;
        sum += v;
        if (v > 0) {
            positive.push_back(v);
            sumLog += std::log(v);
        }
    }
    s.mean = s.n ? sum / static_cast<double>(s.n) : kNormNaN;
    double squares = 0.0;
    for (double v : values)
        if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
    s.sd = s.n > 1 ? std::sqrt(squares / static_cast<double>(s.n - 1)) : kNormNaN;
    s.meanLog = positive.empty() ? kNormNaN : sumLog / static_cast<double>(positive.size());
    if (positive.empty()) {
        s.median = kNormNaN;
    } else {
        const std::size_t half = positive.size() / 2;
        std::nth_element(positive.begin(), positive.begin() + static_cast<std::ptrdiff_t>(half),
                         positive.end());
        s.median = positive[half];
        if (positive.size() % 2 == 0) {
            const double below = *std::max_element(
                positive.begin(), positive.begin() + static_cast<std::ptrdiff_t>(half));
            s.median = 0.5 * (s.median + below);
        }
    }
    return s;
}

double normaliseValue(Normalisation n, const ColumnStatistics& stats, double value) {
    if (!std::isfinite(value)) return kNormNaN;
    switch (n) {
        case Normalisation::kNone:
            return value;
        case Normalisation::kBark:
            return barkFromHz(value);
        case Normalisation::kLobanov:
        case Normalisation::kZScore:
            if (!std::isfinite(stats.sd) || stats.sd == 0.0) return kNormNaN;
            return (value - stats.mean) / stats.sd;
        case Normalisation::kNearey:
            if (value <= 0 || !std::isfinite(stats.meanLog)) return kNormNaN;
            return std::log(value) - stats.meanLog;
        case Normalisation::kSemitones:
            if (value <= 0 || !std::isfinite(stats.median)) return kNormNaN;
            return 12.0 * std::log2(value / stats.median);
    }
    return kNormNaN;
}

SpeakerNormaliser::SpeakerNormaliser(db::Corpus& corpus,
                                     TrackSource& source,
                                     std::string track,
                                     Normalisation normalisation)
    : m_corpus(corpus),
      m_source(source),
      m_track(std::move(track)),
      m_normalisation(normalisation) {
    std::map<schema::RowId, std::string> speakerOfSession;
    for (const schema::Session& s : m_corpus.sessions().sessions())
        speakerOfSession[s.id] = s.speakerName.empty() ? std::string(kNoSpeaker) : s.speakerName;
    for (const schema::Bundle& b : m_corpus.sessions().bundles()) {
        const std::string& speaker = speakerOfSession[b.sessionId];
        m_speakerOfBundle[b.id] = speaker;
        m_bundlesOfSpeaker[speaker].push_back(b.id);
    }
}

const std::string& SpeakerNormaliser::speakerOf(schema::RowId bundleId) const {
    const auto it = m_speakerOfBundle.find(bundleId);
    if (it == m_speakerOfBundle.end())
        throw schema::Error(schema::ErrorKind::kNotFound, "speaker normalisation",
                            fmt::format("no bundle {} in the corpus", bundleId));
    return it->second;
}

const std::vector<ColumnStatistics>& SpeakerNormaliser::statistics(const std::string& speaker) {
    if (const auto it = m_statistics.find(speaker); it != m_statistics.end()) return it->second;
    std::vector<std::vector<double>> columns;
    for (schema::RowId bundle : m_bundlesOfSpeaker[speaker]) {
        try {
            const SampledTrack& t = m_source.get(bundle, m_track);
            if (columns.size() < static_cast<std::size_t>(t.columns))
                columns.resize(static_cast<std::size_t>(t.columns));
            for (std::int64_t f = 0; f < t.frames(); ++f)
                for (int c = 0; c < t.columns; ++c)
                    columns[static_cast<std::size_t>(c)].push_back(t.at(f, c));
        } catch (const schema::Error& e) {
            if (e.kind() != schema::ErrorKind::kNotFound) throw;
        }
    }
    std::vector<ColumnStatistics> stats;
    for (const auto& values : columns) stats.push_back(columnStatistics(values));
    return m_statistics[speaker] = std::move(stats);
}

double SpeakerNormaliser::apply(schema::RowId bundleId, int column, double value) {
    if (m_normalisation == Normalisation::kNone) return value;
    if (m_normalisation == Normalisation::kBark) return barkFromHz(value);
    const std::vector<ColumnStatistics>& stats = statistics(speakerOf(bundleId));
    if (column < 0 || static_cast<std::size_t>(column) >= stats.size()) return kNormNaN;
    return normaliseValue(m_normalisation, stats[static_cast<std::size_t>(column)], value);
}

void SpeakerNormaliser::apply(TrackData& data, const db::eql::ResultList& rows) {
    for (std::size_t f = 0; f < data.frames(); ++f) {
        const schema::RowId bundle = rows[data.row[f]].bundleId;
        for (int c = 0; c < data.columns; ++c) {
            double& v = data.values[f * static_cast<std::size_t>(data.columns) +
                                    static_cast<std::size_t>(c)];
            v = apply(bundle, c, v);
        }
    }
    data.unit = normalisedUnit(m_normalisation, data.unit);
}

}  // namespace prosodb::analysis
