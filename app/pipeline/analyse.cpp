// app/pipeline/analyse.cpp: reads bundles' audio, runs dsp's analyses on worker threads, and
// writes the tracks from the calling thread (a Corpus is not thread-safe).
#include "app/pipeline/analyse.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <regex>
#include <thread>
#include <vector>

#include <fmt/format.h>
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

namespace {

struct Job {
    schema::Bundle bundle;
    std::string label;                // "session/bundle"
    fs::path file;                    // Empty when embedded.
    std::vector<std::uint8_t> bytes;  // Embedded media.
    bool f0 = false, intensity = false, formants = false;
    std::vector<schema::Track> tracks;
    std::exception_ptr error;
};

dsp::Sound loadJob(Job& job) {
    return loadMediaSound(job.file, job.bytes, job.bundle.id);
}

void runJob(Job& job, const AnalyseOptions& options) {
    try {
        const dsp::Sound sound = loadJob(job);
        if (job.f0)
            job.tracks.push_back(f0Track(dsp::analysePitch(sound, options.pitch), options.pitch));
        if (job.intensity)
            job.tracks.push_back(
                intensityTrack(dsp::analyseIntensity(sound, options.intensitySettings),
                               options.intensitySettings));
        if (job.formants) {
            const dsp::FormantTrack formants = dsp::analyseFormants(sound, options.formantSettings);
            job.tracks.push_back(fmTrack(formants, options.formantSettings));
            job.tracks.push_back(bwTrack(formants, options.formantSettings));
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
    const std::string f0Settings = options.pitch.toJson(),
                      intensitySettings = options.intensitySettings.toJson(),
                      formantSettings = options.formantSettings.toJson();

    AnalyseReport report;
    std::vector<Job> jobs;
    for (const schema::Bundle& bundle : corpus.sessions().bundles()) {
        const std::string label = bundle.sessionName + "/" + bundle.name;
        if (pattern && !std::regex_search(label, *pattern)) continue;
        ++report.bundles;
        Job job;
        job.bundle = bundle;
        job.label = label;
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
    return report;
}

}  // namespace prosodb::pipeline
