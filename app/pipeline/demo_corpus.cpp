// app/pipeline/demo_corpus.cpp: Appendix A's prompts, transcribed from the thesis's text.
#include "app/pipeline/demo_corpus.h"

namespace prosodb::pipeline {

const std::vector<DemoItem>& thesisItems() {
    // The vowel-length pairs are read as single words, as the thesis's slides show them; the
    // nursery rhyme ("Twinkle, Twinkle, Little Star", for rhythm) one line at a time.
    static const std::vector<DemoItem> kItems = {
        {"ws_marry", "word-stress", "marry"},
        {"ws_judgment", "word-stress", "judgment"},
        {"ws_later", "word-stress", "later"},
        {"ws_about", "word-stress", "about"},
        {"ws_become", "word-stress", "become"},
        {"ws_secure", "word-stress", "secure"},
        {"ws_align", "word-stress", "align"},
        {"ws_disease", "word-stress", "disease"},
        {"ws_greenhouse", "word-stress", "greenhouse"},
        {"ws_drugstore", "word-stress", "drugstore"},
        {"ws_blackout", "word-stress", "blackout"},
        {"ws_incline", "word-stress", "incline"},
        {"ws_myself", "word-stress", "myself"},
        {"ws_himself", "word-stress", "himself"},
        {"ws_postpone", "word-stress", "postpone"},
        {"wh_where_is_my_suit", "wh-question", "Where is my suit?"},
        {"wh_who_is_he", "wh-question", "Who is he?"},
        {"wh_when_s_the_dance", "wh-question", "When's the dance?"},
        {"wh_where_is_my_coat", "wh-question", "Where is my coat?"},
        {"wh_who_just_came_in", "wh-question", "Who just came in?"},
        {"yn_did_they_come", "yes-no-question", "Did they come?"},
        {"yn_can_you_go_with_us", "yes-no-question", "Can you go with us?"},
        {"yn_are_you_angry", "yes-no-question", "Are you angry?"},
        {"yn_have_you_met_bob", "yes-no-question", "Have you met Bob?"},
        {"yn_is_that_susan", "yes-no-question", "Is that Susan?"},
        {"tag_you_don_t_want_to_go_do_you", "tag-question", "You don't want to go, do you?"},
        {"tag_they_haven_t_seen_him_have_they", "tag-question",
         "They haven't seen him, have they?"},
        {"vl_faze", "vowel-length", "faze"},
        {"vl_face", "vowel-length", "face"},
        {"vl_mat", "vowel-length", "mat"},
        {"vl_mass", "vowel-length", "mass"},
        {"vl_h", "vowel-length", "H"},
        {"vl_age", "vowel-length", "age"},
        {"vl_maid", "vowel-length", "maid"},
        {"vl_mate", "vowel-length", "mate"},
        {"vl_match", "vowel-length", "match"},
        {"vl_madge", "vowel-length", "Madge"},
        {"vl_seed", "vowel-length", "seed"},
        {"vl_seat", "vowel-length", "seat"},
        {"vl_bead", "vowel-length", "bead"},
        {"vl_beat", "vowel-length", "beat"},
        {"vl_kiss", "vowel-length", "kiss"},
        {"vl_kit", "vowel-length", "kit"},
        {"vl_bit", "vowel-length", "bit"},
        {"vl_bid", "vowel-length", "bid"},
        {"vl_bert", "vowel-length", "Bert"},
        {"vl_bird", "vowel-length", "bird"},
        {"vl_log", "vowel-length", "log"},
        {"vl_lock", "vowel-length", "lock"},
        {"vl_mop", "vowel-length", "mop"},
        {"vl_mob", "vowel-length", "mob"},
        {"vl_moot", "vowel-length", "moot"},
        {"vl_moose", "vowel-length", "moose"},
        {"vl_suit", "vowel-length", "suit"},
        {"vl_sued", "vowel-length", "sued"},
        {"vl_buck", "vowel-length", "buck"},
        {"vl_bug", "vowel-length", "bug"},
        {"ss_the_boy_builds_many_models", "sentence-stress", "The boy builds many models."},
        {"ss_the_boy_is_interested_in_constructing_models", "sentence-stress",
         "The boy is interested in constructing models."},
        {"tw_01", "rhythm", "Twinkle, twinkle, little star,"},
        {"tw_02", "rhythm", "How I wonder what you are."},
        {"tw_03", "rhythm", "Up above the world so high,"},
        {"tw_04", "rhythm", "Like a diamond in the sky."},
        {"tw_05", "rhythm", "Twinkle, twinkle, little star,"},
        {"tw_06", "rhythm", "How I wonder what you are!"},
        {"tw_07", "rhythm", "When the blazing sun is gone,"},
        {"tw_08", "rhythm", "When he nothing shines upon,"},
        {"tw_09", "rhythm", "Then you show your little light,"},
        {"tw_10", "rhythm", "Twinkle, twinkle, all the night."},
        {"tw_11", "rhythm", "Twinkle, twinkle, little star,"},
        {"tw_12", "rhythm", "How I wonder what you are!"},
    };
    return kItems;
}

const std::vector<DemoSession>& thesisSessions() {
    static const std::vector<DemoSession> kSessions = {
        {"normal_1", "normal", 1}, {"normal_2", "normal", 2}, {"loud", "loud", 1},
        {"soft", "soft", 1},       {"fast", "fast", 1},       {"slow", "slow", 1},
    };
    return kSessions;
}

}  // namespace prosodb::pipeline
