// importers/festival_script.cpp: the Scheme that walks Festival's Phrase, Word, Syllable, Segment
// and IntEvent relations.
#include "importers/festival_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

// Items get a "pdb_id" feature (1, 2, ... per relation) so that a child can name its parent
// through Festival's feature paths (R:SylStructure.parent.pdb_id); a missing parent reads as 0.
// Item contents are shared between relations, so an id set through Word is seen through
// SylStructure and Phrase too.
constexpr const char* kPrelude = R"scheme(
(define (pdb_top rel)
  (let ((i (utt.relation.first pdb_utt rel)) (out nil))
    (while i (set! out (cons i out)) (set! i (item.next i)))
    (reverse out)))
(define (pdb_number items)
  (let ((n 0))
    (mapcar (lambda (i) (set! n (+ n 1)) (item.set_feat i "pdb_id" n)) items)))
(define (pdb_replace alist key value)
  (mapcar (lambda (p) (if (eq? (car p) key) (list key value) p)) alist))
(define (pdb_say index text wave)
  (set! pdb_utt (eval (list 'Utterance 'Text text)))
  (utt.synth pdb_utt)
  (if (not (equal? pdb_gain 1.0)) (utt.wave.rescale pdb_utt pdb_gain))
  (utt.save.wave pdb_utt wave 'riff)
  (pdb_number (pdb_top 'Phrase))
  (pdb_number (utt.relation.items pdb_utt 'Word))
  (pdb_number (utt.relation.items pdb_utt 'Syllable))
  (format pdb_out "utterance %d\n" index)
  (format pdb_out "text %s\n" text)
  (format pdb_out "rate %s\n" (cadr (assoc 'sample_rate (wave.info (utt.wave pdb_utt)))))
  (format pdb_out "samples %s\n" (cadr (assoc 'num_samples (wave.info (utt.wave pdb_utt)))))
  (mapcar (lambda (p) (format pdb_out "phrase %s %s\n" (item.feat p "pdb_id") (item.name p)))
          (pdb_top 'Phrase))
  (mapcar (lambda (w)
            (format pdb_out "word %s %s %s %s\n" (item.feat w "pdb_id") (item.feat w "R:Phrase.parent.pdb_id")
                    (item.feat w "pos") (item.name w))
            (format pdb_out "token %s %s\n" (item.feat w "pdb_id") (item.feat w "R:Token.parent.name")))
          (utt.relation.items pdb_utt 'Word))
  (mapcar (lambda (s)
            (format pdb_out "syllable %s %s %s %s\n" (item.feat s "pdb_id") (item.feat s "R:SylStructure.parent.pdb_id")
                    (item.feat s "stress") (item.feat s "accented")))
          (utt.relation.items pdb_utt 'Syllable))
  (mapcar (lambda (s)
            (format pdb_out "segment %s %f %s\n" (item.feat s "R:SylStructure.parent.pdb_id") (item.feat s "end")
                    (item.name s)))
          (utt.relation.items pdb_utt 'Segment))
  (mapcar (lambda (e) (format pdb_out "tone %s %s\n" (item.feat e "R:Intonation.parent.pdb_id") (item.name e)))
          (utt.relation.items pdb_utt 'IntEvent))
  (format pdb_out "end\n"))
)scheme";

std::string number(double v) {
    return fmt::format("{:.6f}", v);
}

// ("word" nil (((ph ph) 1) ((ph) 0))): Festival's radio phones are the ARPAbet phones in lower
// case; a syllable's stress is its vowel's (Festival's CMU lexicon folds 2 into 1).
std::string lexiconEntryScheme(const FestivalLexiconEntry& entry) {
    std::string syllables;
    for (const CmuSyllable& syllable : entry.syllables) {
        std::string phones;
        int stress = 0;
        for (const ArpabetPhone& phone : syllable.phones) {
            std::string name = phone.text();
            if (phone.isVowel()) {
                stress = std::max(stress, phone.stress > 0 ? 1 : 0);
                name.pop_back();
            }
            for (char& ch : name)
                ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            phones += (phones.empty() ? "" : " ") + name;
        }
        syllables += fmt::format("(({}) {})", phones, stress);
    }
    return fmt::format("(lex.add.entry '({} nil ({})))\n", schemeString(entry.word), syllables);
}

}  // namespace

void validateFestivalControls(const FestivalControls& c) {
    auto bad = [](const std::string& option, double value, const char* range) {
        throw Error(ErrorKind::kInvalidArgument, fmt::format("{} {}", option, value),
                    fmt::format("is outside {}", range));
    };
    if (!(c.durationStretch > 0.1 && c.durationStretch <= 10))
        bad("--duration-stretch", c.durationStretch, "(0.1, 10]");
    if (!(c.gain > 0 && c.gain <= 100)) bad("--gain", c.gain, "(0, 100]");
    if (c.f0Mean && !(*c.f0Mean >= 20 && *c.f0Mean <= 1000))
        bad("--f0-mean", *c.f0Mean, "[20, 1000] Hz");
    if (c.f0Range && !(*c.f0Range >= 0 && *c.f0Range <= 500))
        bad("--f0-range", *c.f0Range, "[0, 500] Hz");
    for (char ch : c.voice) {
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') {
            throw Error(ErrorKind::kInvalidArgument, "--voice " + c.voice,
                        "a Festival voice name has letters, digits and '_' only");
        }
    }
}

std::string schemeString(const std::string& text) {
    std::string out = "\"";
    for (char ch : text) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (u < 0x20 || u == 0x7f) {
            out += ' ';
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

std::string festivalScript(const std::vector<FestivalLine>& lines,
                           const std::filesystem::path& dump,
                           const FestivalControls& controls) {
    validateFestivalControls(controls);
    std::string s;
    if (!controls.voice.empty()) s += fmt::format("(voice_{})\n", controls.voice);
    for (const FestivalLexiconEntry& entry : controls.lexicon) s += lexiconEntryScheme(entry);
    s += fmt::format("(set! pdb_out (fopen {} \"w\"))\n", schemeString(dump.string()));
    s += fmt::format("(set! pdb_gain {})\n", number(controls.gain));
    s += kPrelude;
    s += "(format pdb_out \"prosodb-festival-dump 1\\n\")\n";
    s += fmt::format("(Parameter.set 'Duration_Stretch {})\n", number(controls.durationStretch));
    if (controls.f0Mean || controls.f0Range) {
        std::string set;
        if (controls.f0Mean)
            set +=
                fmt::format(" (set! int_lr_params (pdb_replace int_lr_params 'target_f0_mean {}))",
                            number(*controls.f0Mean));
        if (controls.f0Range)
            set +=
                fmt::format(" (set! int_lr_params (pdb_replace int_lr_params 'target_f0_std {}))",
                            number(*controls.f0Range));
        s += fmt::format(
            "(if (boundp 'int_lr_params)\n  (begin{})\n  (begin (format pdb_out \"error the voice "
            "has no LR intonation model (int_lr_params) for --f0-mean and --f0-range\\n\") (fclose "
            "pdb_out) (exit 0)))\n",
            set);
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
        s += fmt::format("(pdb_say {} {} {})\n", i + 1, schemeString(lines[i].text),
                         schemeString(lines[i].wave.string()));
    }
    s += "(format pdb_out \"done\\n\")\n(fclose pdb_out)\n";
    return s;
}

}  // namespace prosodb::importers
