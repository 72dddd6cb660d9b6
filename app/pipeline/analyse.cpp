// app/pipeline/analyse.cpp: reads bundles' audio, runs dsp's analyses on worker threads, and
// writes the tracks from the calling thread (a Corpus is not thread-safe).
#include "app/pipeline/analyse.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <exception>
#include <map>
#include <optional>
#include <regex>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/pipeline/media_check.h"
#include "db/session_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "importers/audio_file.h"
#include "importers/emudb.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

dsp::Sound loadSound(const fs::path& file) {
    const schema::AudioData audio = importers::readAudio(file);
    if (audio.info.frames == 0)
        throw Error(ErrorKind::kParse, file.string(), "the file holds no samples");
    return dsp::Sound(audio.samples, audio.info.channels, audio.info.sampleRate);
}

dsp::Sound loadMediaSound(const fs::path& file,
                          std::vector<std::uint8_t>& bytes,
                          schema::RowId bundleId) {
    if (!file.empty()) return loadSound(file);
    const fs::path copy =
        fs::temp_directory_path() / fmt::format("prosodb-media-{}-{}.media", ::getpid(), bundleId);
    importers::writeTextFile(
        copy, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    bytes.clear();
    try {
        dsp::Sound sound = loadSound(copy);
        fs::remove(copy);
        return sound;
    } catch (...) {
        std::error_code ec;
        fs::remove(copy, ec);
        throw;
    }
}

schema::Track f0Track(const dsp::PitchTrack& pitch, const dsp::PitchSettings& settings) {
    schema::Track t;
    t.name = "f0";
    t.startTime = pitch.firstTime;
    t.frameRate = 1.0 / pitch.timeStep;
    t.unit = "Hz";
    t.algorithm = settings.method == dsp::PitchMethod::kRawAc ? "praat-ac" : "praat-filtered-ac";
    t.settings = settings.toJson();
    t.values = pitch.frequency;
    return t;
}

schema::Track intensityTrack(const dsp::IntensityTrack& intensity,
                             const dsp::IntensitySettings& settings) {
    schema::Track t;
    t.name = "intensity";
    t.startTime = intensity.firstTime;
    t.frameRate = 1.0 / intensity.timeStep;
    t.unit = "dB";
    t.algorithm = "praat-intensity";
    t.settings = settings.toJson();
    t.values = intensity.db;
    return t;
}

namespace {

schema::Track formantTrack(const dsp::FormantTrack& formants,
                           const dsp::FormantSettings& settings,
                           const char* name,
                           const std::vector<double>& values) {
    schema::Track t;
    t.name = name;
    t.startTime = formants.firstTime;
    t.frameRate = 1.0 / formants.timeStep;
    t.columns = formants.maxFormants;
    t.unit = "Hz";
    t.algorithm = "praat-burg";
    t.settings = settings.toJson();
    t.values = values;
    return t;
}

}  // namespace

schema::Track fmTrack(const dsp::FormantTrack& formants, const dsp::FormantSettings& settings) {
    return formantTrack(formants, settings, "fm", formants.frequencies);
}

schema::Track bwTrack(const dsp::FormantTrack& formants, const dsp::FormantSettings& settings) {
    return formantTrack(formants, settings, "bw", formants.bandwidths);
}

SpeakerSex speakerSex(const std::string& metadataJson) {
    const nlohmann::json j = nlohmann::json::parse(metadataJson, nullptr, false);
    if (!j.is_object()) return SpeakerSex::kUnknown;
    for (const char* key : {"sex", "gender"}) {
        const auto it = j.find(key);
        if (it == j.end() || !it->is_string()) continue;
        std::string v = it->get<std::string>();
        std::transform(v.begin(), v.end(), v.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (v == "m" || v == "male" || v == "man") return SpeakerSex::kMale;
        if (v == "f" || v == "female" || v == "woman" || v == "w") return SpeakerSex::kFemale;
    }
    return SpeakerSex::kUnknown;
}

std::optional<SpeakerDefaults> speakerDefaults(SpeakerSex sex) {
    switch (sex) {
        case SpeakerSex::kMale:
            return SpeakerDefaults{5000.0, 75.0, 300.0};
        case SpeakerSex::kFemale:
            return SpeakerDefaults{5500.0, 100.0, 500.0};
        case SpeakerSex::kUnknown:
            break;
    }
    return std::nullopt;
}

namespace {

struct Job {
    schema::Bundle bundle;
    std::string label;                // "session/bundle"
    fs::path file;                    // Empty when embedded.
    std::vector<std::uint8_t> bytes;  // Embedded media.
    bool f0 = false, intensity = false, formants = false;
    dsp::PitchSettings pitch;
    dsp::FormantSettings formantSettings;
    std::vector<schema::Track> tracks;
    std::exception_ptr error;
};

dsp::Sound loadJob(Job& job) {
    return loadMediaSound(job.file, job.bytes, job.bundle.id);
}

void runJob(Job& job, const AnalyseOptions& options) {
    try {
        const dsp::Sound sound = loadJob(job);
        if (job.f0) job.tracks.push_back(f0Track(dsp::analysePitch(sound, job.pitch), job.pitch));
        if (job.intensity)
            job.tracks.push_back(
                intensityTrack(dsp::analyseIntensity(sound, options.intensitySettings),
                               options.intensitySettings));
        if (job.formants) {
            const dsp::FormantTrack formants = dsp::analyseFormants(sound, job.formantSettings);
            job.tracks.push_back(fmTrack(formants, job.formantSettings));
            job.tracks.push_back(bwTrack(formants, job.formantSettings));
        }
        for (auto& t : job.tracks) t.bundleId = job.bundle.id;
    } catch (const Error& e) {
        job.error = std::make_exception_ptr(e.within("bundle " + job.label));
    } catch (...) {
        job.error = std::current_exception();
    }
}

// True when the stored track was made by the same algorithm with the same settings.
bool upToDate(db::Corpus& corpus,
              schema::RowId bundle,
              const std::string& name,
              const std::string& algorithm,
              const std::string& settings) {
    for (const db::TrackSummary& s : corpus.tracks().list(bundle))
        if (s.name == name && s.algorithm == algorithm) {
            const auto stored = corpus.tracks().find(bundle, name);
            return stored && stored->settings == settings;
        }
    return false;
}

// The algorithm of a stored track of that name made by something other than `algorithm` (an
// imported emuR forest track "fm", say), or "" when there is none.
std::string otherAlgorithm(db::Corpus& corpus,
                           schema::RowId bundle,
                           const std::string& name,
                           const std::string& algorithm) {
    for (const db::TrackSummary& s : corpus.tracks().list(bundle))
        if (s.name == name && s.algorithm != algorithm) return s.algorithm;
    return {};
}

}  // namespace

AnalyseReport analyseCorpus(db::Corpus& corpus,
                            const AnalyseOptions& options,
                            const AnalyseProgress& progress) {
    if (options.jobs < 1)
        throw Error(ErrorKind::kInvalidArgument, "analyse",
                    fmt::format("--jobs {} is not positive", options.jobs));
    if (!options.f0 && !options.intensity && !options.formants)
        throw Error(ErrorKind::kInvalidArgument, "analyse", "nothing to analyse");
    if (options.f0) options.pitch.validate();
    if (options.intensity) options.intensitySettings.validate();
    if (options.formants) options.formantSettings.validate();
    std::optional<std::regex> pattern;
    if (!options.bundlePattern.empty()) {
        try {
            pattern.emplace(options.bundlePattern);
        } catch (const std::regex_error& e) {
            throw Error(ErrorKind::kInvalidArgument, "--bundle",
                        fmt::format("{:?} is not a regular expression: {}", options.bundlePattern,
                                    e.what()));
        }
    }
    const std::string f0Algorithm =
        options.pitch.method == dsp::PitchMethod::kRawAc ? "praat-ac" : "praat-filtered-ac";
    const std::string intensitySettings = options.intensitySettings.toJson();

    // Each speaker's settings, from its metadata where the options leave them open.
    std::map<std::string, SpeakerSex> sexOf;
    for (const schema::Speaker& s : corpus.sessions().speakers())
        sexOf[s.name] = speakerSex(s.metadata);
    std::map<schema::RowId, std::string> speakerOfSession;
    for (const schema::Session& s : corpus.sessions().sessions())
        speakerOfSession[s.id] = s.speakerName.empty() ? "(no speaker)" : s.speakerName;
    std::map<std::string, SpeakerAnalysis> speakers;
    auto speakerSettings = [&](const std::string& speaker) -> SpeakerAnalysis& {
        auto [it, added] = speakers.try_emplace(speaker);
        SpeakerAnalysis& a = it->second;
        if (!added) return a;
        a.speaker = speaker;
        a.sex = sexOf.count(speaker) ? sexOf[speaker] : SpeakerSex::kUnknown;
        a.formantCeiling = options.formantSettings.ceiling;
        a.pitchFloor = options.pitch.pitchFloor;
        a.pitchCeiling = options.pitch.pitchCeiling;
        const auto defaults = options.speakerSettings ? speakerDefaults(a.sex) : std::nullopt;
        const char* sex = a.sex == SpeakerSex::kMale ? "m" : "f";
        if (!defaults) {
            a.from = options.speakerSettings ? "options (sex unknown)" : "options";
            return a;
        }
        std::vector<std::string> from;
        if (!options.formantCeilingGiven) {
            a.formantCeiling = defaults->formantCeiling;
            from.push_back(fmt::format("formant ceiling from sex {}", sex));
        }
        if (!options.pitchRangeGiven) {
            a.pitchFloor = defaults->pitchFloor;
            a.pitchCeiling = defaults->pitchCeiling;
            from.push_back(fmt::format("pitch range from sex {}", sex));
        }
        a.from = from.empty() ? std::string("options") : fmt::format("{}", fmt::join(from, ", "));
        return a;
    };

    AnalyseReport report;
    std::vector<Job> jobs;
    for (const schema::Bundle& bundle : corpus.sessions().bundles()) {
        const std::string label = bundle.sessionName + "/" + bundle.name;
        if (pattern && !std::regex_search(label, *pattern)) continue;
        ++report.bundles;
        Job job;
        job.bundle = bundle;
        job.label = label;
        SpeakerAnalysis& speaker = speakerSettings(speakerOfSession[bundle.sessionId]);
        ++speaker.bundles;
        job.pitch = options.pitch;
        job.pitch.pitchFloor = speaker.pitchFloor;
        job.pitch.pitchCeiling = speaker.pitchCeiling;
        job.formantSettings = options.formantSettings;
        job.formantSettings.ceiling = speaker.formantCeiling;
        if (options.f0) job.pitch.validate();
        if (options.formants) job.formantSettings.validate();
        const std::string f0Settings = job.pitch.toJson(),
                          formantSettings = job.formantSettings.toJson();
        job.f0 = options.f0 && !upToDate(corpus, bundle.id, "f0", f0Algorithm, f0Settings);
        job.intensity = options.intensity && !upToDate(corpus, bundle.id, "intensity",
                                                       "praat-intensity", intensitySettings);
        if (options.formants && !options.replaceOtherFormants)
            for (const char* name : {"fm", "bw"})
                if (const std::string other = otherAlgorithm(corpus, bundle.id, name, "praat-burg");
                    !other.empty())
                    throw Error(ErrorKind::kInvalidArgument, "bundle " + label,
                                fmt::format("has a track {} made by {}, which --formants would "
                                            "replace (allow it with --replace-formants)",
                                            name, other));
        job.formants = options.formants &&
                       !(upToDate(corpus, bundle.id, "fm", "praat-burg", formantSettings) &&
                         upToDate(corpus, bundle.id, "bw", "praat-burg", formantSettings));
        if (!options.replaceCorrected) {
            const std::pair<bool, const char*> replaced[] = {{job.f0, "f0"},
                                                             {job.intensity, "intensity"},
                                                             {job.formants, "fm"},
                                                             {job.formants, "bw"}};
            for (const auto& [replacing, name] : replaced)
                if (replacing && corpus.tracks().hasCorrections(bundle.id, name))
                    throw Error(ErrorKind::kInvalidArgument, "bundle " + label,
                                fmt::format("track {} has hand corrections (prosodb edit ... "
                                            "track), which analysing it with other settings "
                                            "would discard (allow it with --force)",
                                            name));
        }
        report.unchanged += (options.f0 && !job.f0) + (options.intensity && !job.intensity) +
                            2 * (options.formants && !job.formants);
        if (!job.f0 && !job.intensity && !job.formants) continue;
        const MediaStatus media = checkMedia(corpus, bundle, false);
        if (media.state == MediaState::kEmbedded)
            job.bytes = corpus.sessions().embeddedMedia(bundle.id);
        else if (media.state != MediaState::kOk)
            throw Error(ErrorKind::kNotFound, "bundle " + label, media.message);
        else
            job.file = media.file;
        jobs.push_back(std::move(job));
    }

    std::atomic<std::size_t> next{0}, done{0};
    const std::size_t threads =
        std::min<std::size_t>(static_cast<std::size_t>(options.jobs), jobs.size());
    if (threads <= 1) {
        for (std::size_t i = 0; i < jobs.size(); ++i) {
            if (progress) progress(i, jobs.size(), jobs[i].label);
            runJob(jobs[i], options);
        }
    } else {
        // Workers take bundles in turn; the calling thread only reports progress.
        auto worker = [&] {
            for (std::size_t i; (i = next++) < jobs.size();) {
                runJob(jobs[i], options);
                ++done;
            }
        };
        std::vector<std::thread> pool;
        for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
        // What progress throws (a cancel) stops the workers at their next bundle, not the program.
        std::exception_ptr stopped;
        while (done < jobs.size() && !stopped) {
            try {
                if (progress)
                    progress(done, jobs.size(),
                             jobs[std::clamp<std::size_t>(next.load(), 1, jobs.size()) - 1].label);
                std::this_thread::sleep_for(std::chrono::milliseconds(50));
            } catch (...) {
                stopped = std::current_exception();
                next = jobs.size();
            }
        }
        for (auto& t : pool) t.join();
        if (stopped) std::rethrow_exception(stopped);
    }
    if (progress) progress(jobs.size(), jobs.size(), "");
    for (const Job& job : jobs)
        if (job.error) std::rethrow_exception(job.error);

    db::Transaction transaction = corpus.transaction();
    for (const Job& job : jobs)
        for (const schema::Track& track : job.tracks) {
            corpus.tracks().put(track);
            ++report.written;
        }
    transaction.commit();
    for (auto& [name, speaker] : speakers) report.speakers.push_back(std::move(speaker));
    return report;
}

}  // namespace prosodb::pipeline
