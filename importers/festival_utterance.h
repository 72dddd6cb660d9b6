// importers/festival_utterance.h: Festival's utterance structure (as dumped by festival_script.h's
// script) read into the thesis hierarchy.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "importers/arpabet.h"
#include "schema/hierarchy.h"

namespace prosodb::importers {

// Festival's Phrase relation: its top items, named by the break that ends them ("B", "BB").
struct FestivalPhrase {
    std::string name;
};

struct FestivalWord {
    std::size_t phrase = 0;    // 0-based index into FestivalUtterance::phrases.
    std::string name;          // Festival's word ("nineteen"), as pronounced.
    std::string partOfSpeech;  // Festival's tagger's tag ("nn", "vbd", "prp").
    std::string token;  // The text token it came from ("1999"); empty when Festival gave none.
};

struct FestivalSyllable {
    std::size_t word = 0;  // 0-based index into FestivalUtterance::words.
    int stress = 0;        // Lexical stress 0-2 (Festival's CMU lexicon gives 0 or 1).
    bool accented =
        false;  // Festival's "accented" feature: it has a tone (a boundary tone counts).
    std::vector<std::string> tones;  // Intonation events on it ("H*", "L-L%"), in Festival's order.
};

// A timed phone of Festival's Segment relation.
struct FestivalSegment {
    std::string name;  // Radio phone set: "ax", "aa", "pau".
    double end = 0;    // Seconds from the start of the wave; segments abut, the first starts at 0.
    std::ptrdiff_t syllable = -1;  // 0-based index into syllables; -1 for pauses.
    std::vector<ArpabetPhone>
        phonemes;  // festivalToArpabet(name, the syllable's stress); empty for pauses.
};

struct FestivalUtterance {
    std::string text;          // The line that was synthesised.
    double sampleRate = 0;     // Hz of the wave Festival wrote.
    std::int64_t samples = 0;  // Frames of that wave.
    std::vector<FestivalPhrase> phrases;
    std::vector<FestivalWord> words;
    std::vector<FestivalSyllable> syllables;
    std::vector<FestivalSegment> segments;
};

// Parses the line-oriented dump the script of festival_script.h prints, one block per utterance:
//   prosodb-festival-dump 1
//   utterance 1 / text <line> / rate <Hz> / samples <n>
//   phrase <id> <name> / word <id> <phrase id> <pos> <name> / token <word id> <text>
//   syllable <id> <word id> <stress> <accented> / segment <syllable id or 0> <end s> <phone>
//   tone <syllable id> <name> / end
// ...and a final "done". Ids are 1-based and consecutive per utterance. Fails with kParse
// "where:line: problem" for a missing header, version or final "done" (Festival stopped early),
// an unknown record, a missing or malformed field, an id out of sequence or referring to
// nothing, end times that are not increasing, a phone outside Festival's radio set, a non-pause
// phone outside any syllable, a rate outside (0, 1 MHz] or a wave longer than an hour;
// kUnsupported "Festival: <what>" for the script's "error <what>" record.
std::vector<FestivalUtterance> parseFestivalDump(std::string_view text, const std::string& where);

// What the thesis hierarchy (schema::thesisHierarchy) holds for an utterance, at its own rate:
//   Utterance: one item labelled with the text;
//   Phrase: Festival's phrases, labelled with the boundary tone Festival put on the phrase's
//     syllables ("L-L%") or, when there is none, the break name ("B", "BB");
//   Word: the word, Accent "S" when one of its syllables has a pitch accent else "W", Text the
//   token; Syllable: "S" for stress 1 or 2 else "W", Pitch_Accent the first tone that is not a
//   phrase or
//     boundary tone ("H*"), "" when none;
//   Phoneme: the ARPAbet phonemes of each non-pause segment (two for el, em, en);
//   Phonetic: every segment, pauses included, labelled with Festival's phone, from
//     round(previous end · rate) to round(end · rate) samples (sampleDur = that − start − 1).
// Links Utterance→Phrase→Word→Syllable→Phoneme→Phonetic; local ids 1, 2, ... in level order.
// kParse naming `where` for a segment shorter than one sample or ending more than one sample
// after the wave (a last end within one sample is clipped to the wave).
schema::Annotation festivalAnnotation(const FestivalUtterance& utterance, const std::string& where);

}  // namespace prosodb::importers
