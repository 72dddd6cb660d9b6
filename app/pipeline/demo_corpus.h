// app/pipeline/demo_corpus.h: the thesis's prosody corpus (its Appendix A) and how it was recorded.
#pragma once

#include <string>
#include <vector>

namespace prosodb::pipeline {

// One prompt of the corpus: what the speaker read, and the part of the study it serves.
struct DemoItem {
    std::string name;   // Bundle name, e.g. "ws_marry", "wh_where_is_my_suit".
    std::string group;  // "word-stress", "wh-question", "yes-no-question", "tag-question",
                        // "vowel-length", "sentence-stress", "rhythm".
    std::string text;
};

// A recording session: every item once under one speaking condition.
struct DemoSession {
    std::string name;       // "normal_1", "normal_2", "loud", "soft", "fast", "slow".
    std::string condition;  // "normal", "loud", "soft", "fast", "slow".
    int repetition = 1;
};

// The prompts of Appendix A as far as the thesis's text preserves them (its pages 33-38,
// more word-stress words, are missing from the copy in shared/reference), in its order.
const std::vector<DemoItem>& thesisItems();

// The thesis's protocol: every item twice normally, then once loud, soft, fast and slow.
const std::vector<DemoSession>& thesisSessions();

}  // namespace prosodb::pipeline
