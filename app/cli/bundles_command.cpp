// app/cli/bundles_command.cpp: `prosodb bundles CORPUS list|assign|status|comment|comments|export|
// import`, who annotates which bundle, how far the work is, and the comments left on it.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/delimited_output.h"
#include "app/cli/output.h"
#include "app/cli/result_output.h"
#include "app/pipeline/bundle_lists.h"
#include "db/bundle_list_store.h"
#include "db/corpus.h"
#include "importers/emudb.h"
#include "importers/emur_bundle_list.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

namespace fs = std::filesystem;
using schema::Error;
using schema::ErrorKind;

struct BundlesOptions {
    std::string corpus;
    std::string bundle;  // Regular expression over session/name.
    std::string annotator;
    bool unassigned = false;
    std::string status;
    std::string text;
    std::string author;
    std::optional<double> at;
    std::string path;
    std::vector<std::string> files;
    ResultFormat format = ResultFormat::kTable;
};

std::optional<std::regex> bundlePattern(const std::string& text) {
    if (text.empty()) return std::nullopt;
    try {
        return std::regex(text);
    } catch (const std::regex_error& e) {
        throw Error(ErrorKind::kInvalidArgument, "--bundle " + text,
                    fmt::format("is not a regular expression: {}", e.what()));
    }
}

schema::BundleStatus statusOf(const std::string& text) {
    const auto status = schema::parseBundleStatus(text);
    if (!status)
        throw Error(ErrorKind::kInvalidArgument, "status " + text,
                    "is not todo, in-progress or finished");
    return *status;
}

std::string defaultAuthor() {
    const char* user = std::getenv("USER");
    return user && *user ? user : "prosodb";
}

// The bundles the options select, with their work; kNotFound when the pattern selects none, so
// that a typing error is not taken for an empty corpus.
std::vector<schema::BundleWork> selected(db::Corpus& corpus, const BundlesOptions& o) {
    db::BundleWorkFilter filter;
    if (o.unassigned)
        filter.annotator = "";
    else if (!o.annotator.empty())
        filter.annotator = o.annotator;
    if (!o.status.empty()) filter.status = statusOf(o.status);
    const auto pattern = bundlePattern(o.bundle);
    std::vector<schema::BundleWork> out;
    for (schema::BundleWork& w : corpus.bundleLists().list(filter))
        if (!pattern || std::regex_search(w.session + "/" + w.bundle, *pattern))
            out.push_back(std::move(w));
    return out;
}

std::vector<schema::RowId> idsOf(const std::vector<schema::BundleWork>& work,
                                 const std::string& pattern) {
    if (work.empty()) throw Error(ErrorKind::kNotFound, "--bundle " + pattern, "matches no bundle");
    std::vector<schema::RowId> ids;
    for (const schema::BundleWork& w : work) ids.push_back(w.bundleId);
    return ids;
}

void printWork(const std::vector<schema::BundleWork>& rows, ResultFormat format) {
    const std::vector<std::string> header{"session", "bundle",   "annotator",
                                          "status",  "comments", "latest_comment"};
    const auto cells = [](const schema::BundleWork& w) {
        return std::vector<std::string>{w.session,
                                        w.bundle,
                                        w.annotator,
                                        std::string(schema::bundleStatusName(w.status)),
                                        std::to_string(w.comments),
                                        w.latestComment};
    };
    if (format == ResultFormat::kJson) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& w : rows)
            out.push_back({{"session", w.session},
                           {"bundle", w.bundle},
                           {"annotator", w.annotator},
                           {"status", schema::bundleStatusName(w.status)},
                           {"comments", w.comments},
                           {"latest_comment", w.latestComment}});
        printJson(std::cout, out);
    } else if (format == ResultFormat::kTable) {
        Table table(header, {false, false, false, false, true, false});
        for (const auto& w : rows) table.add(cells(w));
        if (table.empty())
            std::cout << "no bundles\n";
        else
            table.print(std::cout);
    } else {
        const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
        writeDelimitedLine(std::cout, header, kind);
        for (const auto& w : rows) writeDelimitedLine(std::cout, cells(w), kind);
    }
}

void printComments(db::Corpus& corpus,
                   const std::vector<schema::BundleWork>& work,
                   ResultFormat format) {
    const std::vector<std::string> header{"session", "bundle", "id",  "time",
                                          "author",  "at",     "text"};
    std::vector<std::vector<std::string>> rows;
    nlohmann::json rowsJson = nlohmann::json::array();
    for (const schema::BundleWork& w : work) {
        for (const schema::BundleComment& c : corpus.bundleLists().comments(w.bundleId)) {
            const std::string at = c.positionSeconds ? dataNumber(*c.positionSeconds) : "";
            rows.push_back(
                {w.session, w.bundle, std::to_string(c.id), c.time, c.author, at, c.text});
            rowsJson.push_back({{"session", w.session},
                                {"bundle", w.bundle},
                                {"id", c.id},
                                {"time", c.time},
                                {"author", c.author},
                                {"at", c.positionSeconds ? nlohmann::json(*c.positionSeconds)
                                                         : nlohmann::json(nullptr)},
                                {"text", c.text}});
        }
    }
    if (format == ResultFormat::kJson) {
        printJson(std::cout, rowsJson);
    } else if (format == ResultFormat::kTable) {
        Table table(header, {false, false, true, false, false, true, false});
        for (auto& r : rows) table.add(std::move(r));
        if (table.empty())
            std::cout << "no comments\n";
        else
            table.print(std::cout);
    } else {
        const Delimited kind = format == ResultFormat::kCsv ? Delimited::kCsv : Delimited::kTsv;
        writeDelimitedLine(std::cout, header, kind);
        for (const auto& r : rows) writeDelimitedLine(std::cout, r, kind);
    }
}

void addComment(const BundlesOptions& o) {
    db::Corpus corpus = db::Corpus::open(o.corpus);
    const std::vector<schema::BundleWork> work = selected(corpus, o);
    if (work.size() != 1)
        throw Error(ErrorKind::kInvalidArgument, "--bundle " + o.bundle,
                    fmt::format("matches {} bundles; a comment belongs to one", work.size()));
    schema::BundleComment comment;
    comment.bundleId = work[0].bundleId;
    comment.author = o.author.empty() ? defaultAuthor() : o.author;
    comment.text = o.text;
    comment.positionSeconds = o.at;
    const schema::RowId id = corpus.bundleLists().addComment(comment);
    std::cerr << fmt::format("added comment {} to {}/{}\n", id, work[0].session, work[0].bundle);
}

void exportLists(const BundlesOptions& o) {
    db::Corpus corpus = db::Corpus::open(o.corpus, db::OpenMode::kReadOnly);
    const fs::path target(o.path);
    if (fs::is_directory(target) || o.path.ends_with("/")) {
        fs::create_directories(target);
        std::vector<std::string> names = pipeline::annotators(corpus);
        if (!o.annotator.empty()) names = {o.annotator};
        for (const std::string& name : names) {
            const auto entries = pipeline::bundleListOf(corpus, name);
            const fs::path file = target / importers::bundleListFileName(name);
            importers::writeTextFile(file, importers::emurBundleListJson(entries));
            std::cerr << fmt::format("wrote {} ({} bundles)\n", file.string(), entries.size());
        }
        if (names.empty()) std::cerr << "no bundle is assigned to an annotator: nothing written\n";
        return;
    }
    std::string annotator =
        o.annotator.empty() ? importers::bundleListAnnotator(target) : o.annotator;
    if (annotator.empty())
        throw Error(ErrorKind::kInvalidArgument, o.path,
                    "whose list? give --annotator, or name the file NAME_bundleList.json");
    const auto entries = pipeline::bundleListOf(corpus, annotator);
    importers::writeTextFile(target, importers::emurBundleListJson(entries));
    std::cerr << fmt::format("wrote {} ({} bundles of {})\n", target.string(), entries.size(),
                             annotator);
}

void importLists(const BundlesOptions& o) {
    db::Corpus corpus = db::Corpus::open(o.corpus);
    for (const std::string& file : o.files) {
        const auto entries = importers::readEmurBundleList(file);
        const std::string annotator =
            o.annotator.empty() ? importers::bundleListAnnotator(file) : o.annotator;
        const pipeline::BundleListImport r =
            pipeline::importBundleList(corpus, entries, annotator, file);
        std::cerr << fmt::format("{}: {} bundles assigned to {}, {} finished, {} comments added\n",
                                 file, r.assigned, r.annotator, r.finished, r.commentsAdded);
    }
}

void addSelection(CLI::App& command, BundlesOptions& o) {
    command.add_option("--bundle", o.bundle,
                       "Only bundles whose session/name matches this regular expression");
}

void addBundlesCommand(CLI::App& app) {
    auto o = std::make_shared<BundlesOptions>();
    CLI::App* command = app.add_subcommand(
        "bundles",
        "Annotation work: who annotates which bundle, its status (todo, in progress, finished) "
        "and comments; emuR's bundle lists (NAME_bundleList.json) in and out");
    command->add_option("CORPUS", o->corpus, "Corpus file")->required();
    command->require_subcommand(1);

    CLI::App* list = command->add_subcommand("list", "List bundles with annotator and status");
    addSelection(*list, *o);
    list->add_option("--annotator", o->annotator, "Only this annotator's bundles");
    list->add_flag("--unassigned", o->unassigned, "Only bundles assigned to nobody");
    list->add_option("--status", o->status,
                     "Only bundles of this status: todo|in-progress|finished");
    addResultFormatOption(*list, o->format);
    list->callback([o] {
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        printWork(selected(corpus, *o), o->format);
    });

    CLI::App* assign = command->add_subcommand(
        "assign", "Assign the selected bundles to an annotator (--nobody: to nobody)");
    assign->add_option("ANNOTATOR", o->annotator, "Who annotates them");
    addSelection(*assign, *o);
    assign->add_flag("--nobody", o->unassigned, "Take them from their annotator");
    assign->callback([o] {
        if (o->annotator.empty() == !o->unassigned)
            throw Error(ErrorKind::kInvalidArgument, "bundles assign",
                        "give an ANNOTATOR or --nobody");
        db::Corpus corpus = db::Corpus::open(o->corpus);
        const std::string annotator = o->unassigned ? "" : o->annotator;
        BundlesOptions all = *o;
        all.annotator.clear();
        all.unassigned = false;
        const auto ids = idsOf(selected(corpus, all), o->bundle);
        corpus.bundleLists().assign(ids, annotator);
        std::cerr << fmt::format("assigned {} bundles to {}\n", ids.size(),
                                 annotator.empty() ? "nobody" : annotator);
    });

    CLI::App* status = command->add_subcommand("status", "Set the selected bundles' status");
    status->add_option("STATUS", o->status, "todo, in-progress or finished")->required();
    addSelection(*status, *o);
    status->callback([o] {
        const schema::BundleStatus value = statusOf(o->status);
        db::Corpus corpus = db::Corpus::open(o->corpus);
        BundlesOptions all = *o;
        all.status.clear();
        const auto ids = idsOf(selected(corpus, all), o->bundle);
        corpus.bundleLists().setStatus(ids, value);
        std::cerr << fmt::format("set {} bundles {}\n", ids.size(),
                                 schema::bundleStatusName(value));
    });

    CLI::App* comment = command->add_subcommand("comment", "Add a comment to one bundle");
    comment->add_option("TEXT", o->text, "The comment")->required();
    addSelection(*comment, *o);
    comment->add_option("--author", o->author, "Who comments (default: $USER)");
    comment->add_option("--at", o->at, "Where in the bundle it points, in seconds");
    comment->callback([o] { addComment(*o); });

    CLI::App* comments = command->add_subcommand("comments", "List the selected bundles' comments");
    addSelection(*comments, *o);
    addResultFormatOption(*comments, o->format);
    comments->callback([o] {
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        printComments(corpus, selected(corpus, *o), o->format);
    });

    CLI::App* exportList = command->add_subcommand(
        "export",
        "Write emuR bundle lists: to a folder, NAME_bundleList.json per annotator (an emuDB's "
        "bundleLists/); to a file, one annotator's (--annotator, or from the file's name)");
    exportList->add_option("PATH", o->path, "Folder or .json file")->required();
    exportList->add_option("--annotator", o->annotator, "Only this annotator's list");
    exportList->callback([o] { exportLists(*o); });

    CLI::App* importList = command->add_subcommand(
        "import",
        "Read emuR bundle lists: the bundles are assigned to the list's annotator (from the "
        "file name NAME_bundleList.json, or --annotator), finishedEditing marks them finished, "
        "comments are added; each file one transaction");
    importList->add_option("FILE", o->files, "Bundle-list JSON files")->required();
    importList->add_option("--annotator", o->annotator, "Whose list (default: from the file name)");
    importList->callback([o] { importLists(*o); });
}

const CommandRegistration kBundles{"", 23, addBundlesCommand};

}  // namespace

}  // namespace prosodb::cli
