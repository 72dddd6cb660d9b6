// app/analysis/viseme_library_json.cpp: the library's JSON layout and CSV rows.
#include "app/analysis/viseme_library_json.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/analysis/synthetic_mark.h"

namespace prosodb::analysis {

namespace {

constexpr std::size_t kJsonParameters = fitting::kRigParameters;

nlohmann::json number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json summaryJson(const fitting::SampleSummary& s) {
    return {{"n", s.n}, {"mean", number(s.n ? s.mean : NAN)}, {"sd", number(s.n > 1 ? s.sd : NAN)}};
}

}  // namespace

std::string visemeCsvNumber(double value) {
    if (std::isnan(value)) return "NA";
    if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
    return fmt::format("{}", value);
}

nlohmann::json visemeSyntheticNoteJson(const std::optional<std::string>& note) {
    return note ? nlohmann::json(syntheticMarkerText(*note)) : nlohmann::json(nullptr);
}

std::vector<std::vector<std::string>> withSyntheticColumn(
    std::vector<std::vector<std::string>> rows, bool synthetic) {
    for (std::size_t i = 0; i < rows.size(); ++i)
        rows[i].push_back(i == 0 ? "synthetic" : synthetic ? "true" : "false");
    return rows;
}

nlohmann::json visemeLibraryJson(const VisemeLibrary& lib) {
    nlohmann::json j;
    j["format"] = kVisemeLibraryFormat;
    j["version"] = kVisemeLibraryVersion;
    j["created"] = lib.created;
    j["corpus"] = {{"path", lib.corpusPath}, {"name", lib.corpusName}, {"uuid", lib.corpusUuid}};
    j["query"] = lib.query;
    j["grouping"] = visemeGroupingName(lib.grouping);
    j["fit_selector"] =
        lib.fitSelector.empty() ? nlohmann::json(nullptr) : nlohmann::json(lib.fitSelector);
    j["midpoint"] =
        "value at (start + end) / 2, linearly interpolated between the two fitted frames around it";
    j["points"] = lib.points;
    j["hits"] = lib.hits;
    j["hits_without_fit"] = lib.hitsWithoutFit;
    const auto& names = fitting::rigParameterNames();
    j["parameters"] = std::vector<std::string>(names.begin(), names.end());
    nlohmann::json fits = nlohmann::json::array();
    nlohmann::json rigs = nlohmann::json::array();
    std::vector<schema::RowId> rigIds;
    for (const VisemeFitSource& f : lib.fits) {
        nlohmann::json settings = nlohmann::json::parse(f.settings, nullptr, false);
        if (settings.is_discarded()) settings = f.settings;
        fits.push_back({{"id", f.fitId},
                        {"take", f.takeId},
                        {"take_name", f.takeName},
                        {"bundle", f.bundle},
                        {"method", f.method},
                        {"settings", settings},
                        {"created", f.created},
                        {"rig", f.rigId}});
        if (std::find(rigIds.begin(), rigIds.end(), f.rigId) == rigIds.end()) {
            rigIds.push_back(f.rigId);
            rigs.push_back({{"id", f.rigId}, {"name", f.rigName}, {"sha256", f.rigSha256}});
        }
    }
    j["fits"] = fits;
    j["rigs"] = rigs;
    std::vector<double> timesNorm;
    for (int i = 0; i < lib.points; ++i)
        timesNorm.push_back(static_cast<double>(i) / (lib.points - 1));
    j["times_norm"] = timesNorm;
    nlohmann::json groups = nlohmann::json::array();
    for (const VisemeGroup& g : lib.groups) {
        nlohmann::json o;
        o["key"] = g.key;
        o["phoneme"] = g.phoneme;
        o["stress"] = g.stress ? nlohmann::json(*g.stress) : nlohmann::json(nullptr);
        o["condition"] = g.condition ? nlohmann::json(*g.condition) : nlohmann::json(nullptr);
        o["n"] = g.n;
        o["duration_ms"] = summaryJson(g.durationMs);
        nlohmann::json mean = nlohmann::json::array(), sd = nlohmann::json::array(),
                       n = nlohmann::json::array();
        for (const auto& s : g.midpoint) {
            mean.push_back(number(s.n ? s.mean : NAN));
            sd.push_back(number(s.n > 1 ? s.sd : NAN));
            n.push_back(s.n);
        }
        o["midpoint"] = {{"mean", mean}, {"sd", sd}, {"n", n}};
        nlohmann::json tmean = nlohmann::json::array(), tsd = nlohmann::json::array();
        for (const auto& point : g.trajectory) {
            nlohmann::json m = nlohmann::json::array(), s = nlohmann::json::array();
            for (const auto& v : point) {
                m.push_back(number(v.n ? v.mean : NAN));
                s.push_back(number(v.n > 1 ? v.sd : NAN));
            }
            tmean.push_back(m);
            tsd.push_back(s);
        }
        o["trajectory"] = {{"mean", tmean}, {"sd", tsd}};
        nlohmann::json cov = nlohmann::json::array();
        for (const auto& row : g.covariance) {
            nlohmann::json r = nlohmann::json::array();
            for (double v : row) r.push_back(number(v));
            cov.push_back(r);
        }
        o["covariance"] = {{"n", g.covarianceN}, {"matrix", cov}};
        groups.push_back(std::move(o));
    }
    j["groups"] = groups;
    return j;
}

std::vector<std::vector<std::string>> visemeLibraryCsvRows(const VisemeLibrary& lib) {
    const auto& names = fitting::rigParameterNames();
    std::vector<std::string> header{"key",       "phoneme",  "stress", "condition", "n",
                                    "parameter", "mid_mean", "mid_sd", "mid_n"};
    for (int i = 0; i < lib.points; ++i) header.push_back(fmt::format("traj_{}", i));
    for (const std::string& name : names) header.push_back("cov_" + name);
    std::vector<std::vector<std::string>> rows{header};
    for (const VisemeGroup& g : lib.groups) {
        for (std::size_t p = 0; p < kJsonParameters; ++p) {
            const auto& s = g.midpoint[p];
            std::vector<std::string> row{g.key,
                                         g.phoneme,
                                         g.stress ? std::to_string(*g.stress) : "NA",
                                         g.condition ? *g.condition : "NA",
                                         std::to_string(g.n),
                                         names[p],
                                         visemeCsvNumber(s.n ? s.mean : NAN),
                                         visemeCsvNumber(s.n > 1 ? s.sd : NAN),
                                         std::to_string(s.n)};
            for (const auto& point : g.trajectory)
                row.push_back(visemeCsvNumber(point[p].n ? point[p].mean : NAN));
            for (std::size_t q = 0; q < kJsonParameters; ++q)
                row.push_back(visemeCsvNumber(g.covariance[p][q]));
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

namespace {

nlohmann::json errorJson(const PredictionError& e) {
    nlohmann::json each = nlohmann::json::array();
    for (double v : e.parameterRms) each.push_back(number(v));
    return {{"frames", e.frames},
            {"parameter_rms", number(e.parameterRmsAll)},
            {"parameter_rms_each", each},
            {"marker_samples", e.markerSamples},
            {"marker_rms_mm", number(e.markerRmsMm)},
            {"fit_marker_rms_mm", number(e.fitMarkerRmsMm)}};
}

std::vector<std::string> errorCells(const std::string& section,
                                    const std::string& name,
                                    std::size_t tokens,
                                    std::size_t segments,
                                    std::size_t pooled,
                                    std::size_t table,
                                    const PredictionError& e) {
    std::vector<std::string> row{section,
                                 name,
                                 std::to_string(tokens),
                                 std::to_string(segments),
                                 std::to_string(e.frames),
                                 std::to_string(pooled),
                                 std::to_string(table),
                                 visemeCsvNumber(e.parameterRmsAll),
                                 std::to_string(e.markerSamples),
                                 visemeCsvNumber(e.markerRmsMm),
                                 visemeCsvNumber(e.fitMarkerRmsMm)};
    for (double v : e.parameterRms) row.push_back(visemeCsvNumber(v));
    return row;
}

}  // namespace

nlohmann::json visemeEvaluationJson(const VisemeEvaluation& ev) {
    nlohmann::json j;
    j["method"] = "leave-one-word-out";
    j["grouping"] = visemeGroupingName(ev.grouping);
    j["stress"] = ev.stress == StressChoice::kMatching ? "matching" : "opposite";
    j["compared"] = ev.compared;
    j["markers"] = ev.markers;
    j["hits_without_word"] = ev.hitsWithoutWord;
    j["overall"] = errorJson(ev.overall);
    nlohmann::json words = nlohmann::json::array();
    for (const WordEvaluation& w : ev.words) {
        nlohmann::json o = errorJson(w.error);
        o["word"] = w.word;
        o["tokens"] = w.tokens;
        o["segments"] = w.segments;
        o["hits_left_out"] = w.hitsLeftOut;
        o["pooled_fallbacks"] = w.pooledFallbacks;
        o["table_fallbacks"] = w.tableFallbacks;
        words.push_back(std::move(o));
    }
    j["words"] = words;
    nlohmann::json phonemes = nlohmann::json::array();
    for (const PhonemeEvaluation& p : ev.phonemes) {
        nlohmann::json o = errorJson(p.error);
        o["key"] = p.key;
        o["segments"] = p.segments;
        phonemes.push_back(std::move(o));
    }
    j["phonemes"] = phonemes;
    return j;
}

std::vector<std::vector<std::string>> visemeEvaluationCsvRows(const VisemeEvaluation& ev) {
    std::vector<std::string> header{"section",          "name",
                                    "tokens",           "segments",
                                    "frames",           "pooled_fallbacks",
                                    "table_fallbacks",  "param_rms",
                                    "marker_samples",   "marker_rms_mm",
                                    "fit_marker_rms_mm"};
    for (const std::string& name : fitting::rigParameterNames()) header.push_back("rms_" + name);
    std::vector<std::vector<std::string>> rows{header};
    std::size_t tokens = 0, segments = 0, pooled = 0, table = 0;
    for (const WordEvaluation& w : ev.words) {
        rows.push_back(errorCells("word", w.word, w.tokens, w.segments, w.pooledFallbacks,
                                  w.tableFallbacks, w.error));
        tokens += w.tokens;
        segments += w.segments;
        pooled += w.pooledFallbacks;
        table += w.tableFallbacks;
    }
    for (const PhonemeEvaluation& p : ev.phonemes)
        rows.push_back(errorCells("phoneme", p.key, 0, p.segments, 0, 0, p.error));
    rows.push_back(errorCells("all", "", tokens, segments, pooled, table, ev.overall));
    return rows;
}

}  // namespace prosodb::analysis
