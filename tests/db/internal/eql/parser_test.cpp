// tests/db/internal/eql/parser_test.cpp: the EQL2 parser: emuR's splitting rules and errors that
// point.
#include "db/internal/eql/parser.h"

#include <gtest/gtest.h>

#include "schema/error.h"

namespace prosodb::db::eql {
namespace {

const LabelTerm& label(const Node& n, std::size_t i = 0) {
    return std::get<LabelTerm>(n.terms.at(i).body);
}

// The 1-based character the parser's error points at, or 0 when it did not fail.
int errorCharacter(const std::string& query, std::string* message = nullptr) {
    try {
        parseQuery(query);
    } catch (const schema::Error& e) {
        EXPECT_EQ(e.kind(), schema::ErrorKind::kParse);
        if (message) *message = e.message();
        const std::string prefix = "query, character ";
        EXPECT_EQ(e.where().rfind(prefix, 0), 0u) << e.where();
        return std::stoi(e.where().substr(prefix.size()));
    }
    return 0;
}

TEST(EqlParserTest, SimpleLabelQueryIsOneTermWithAttributeOperatorAndLabel) {
    const Query q = parseQuery("  Phonetic == n ");
    ASSERT_EQ(q.root->kind, Node::Kind::kConjunction);
    ASSERT_EQ(q.root->terms.size(), 1u);
    const LabelTerm& t = label(*q.root);
    EXPECT_EQ(t.attribute, "Phonetic");
    EXPECT_EQ(t.attributeOffset, 2u);
    EXPECT_EQ(t.op, LabelOp::kEqual);
    ASSERT_EQ(t.alternatives.size(), 1u);
    EXPECT_EQ(t.alternatives[0].text, "n");
    EXPECT_FALSE(t.alternatives[0].quoted);
    EXPECT_FALSE(t.projected);
}

TEST(EqlParserTest, OperatorsAreFoundWithOrWithoutSpaces) {
    EXPECT_EQ(label(*parseQuery("Phonetic=~a").root).op, LabelOp::kMatch);
    EXPECT_EQ(label(*parseQuery("Phonetic !~ a").root).op, LabelOp::kNotMatch);
    EXPECT_EQ(label(*parseQuery("Phonetic!=a").root).op, LabelOp::kNotEqual);
    EXPECT_EQ(label(*parseQuery("Phonetic = a").root).op, LabelOp::kEqual);
    EXPECT_EQ(label(*parseQuery("Phonetic = a").root).alternatives[0].text, "a");
}

TEST(EqlParserTest, AlternativesSplitOnBarsOutsideQuotes) {
    const Query q = parseQuery("Phonetic == a | 'b|c' |d");
    const LabelTerm& t = label(*q.root);
    ASSERT_EQ(t.alternatives.size(), 3u);
    EXPECT_EQ(t.alternatives[0].text, "a");
    EXPECT_EQ(t.alternatives[1].text, "b|c");
    EXPECT_TRUE(t.alternatives[1].quoted);
    EXPECT_EQ(t.alternatives[2].text, "d");
}

TEST(EqlParserTest, QuotedLabelsMayHoldOperatorsAndCarets) {
    const Query q = parseQuery("Phonetic =~ '^d.*'");
    const LabelTerm& t = label(*q.root);
    EXPECT_EQ(t.alternatives[0].text, "^d.*");
    EXPECT_TRUE(t.alternatives[0].quoted);
}

TEST(EqlParserTest, HashMayBeFollowedBySpace) {
    const Query q = parseQuery("[Syllable == S ^ # Phonetic == s]");
    ASSERT_EQ(q.root->kind, Node::Kind::kDomination);
    EXPECT_TRUE(label(*q.root->right).projected);
    EXPECT_EQ(label(*q.root->right).attribute, "Phonetic");
    EXPECT_FALSE(label(*q.root->left).projected);
}

TEST(EqlParserTest, AmpersandBindsTighterThanDomination) {
    const Query q = parseQuery("[Syllable == S ^ Text == the & Accent == W]");
    ASSERT_EQ(q.root->kind, Node::Kind::kDomination);
    EXPECT_EQ(q.root->left->terms.size(), 1u);
    ASSERT_EQ(q.root->right->terms.size(), 2u);
    EXPECT_EQ(label(*q.root->right, 1).attribute, "Accent");
}

TEST(EqlParserTest, AmpersandBindsTighterThanSequence) {
    const Query q = parseQuery("[Text == the & Accent == W -> Text == cat]");
    ASSERT_EQ(q.root->kind, Node::Kind::kSequence);
    EXPECT_EQ(q.root->left->terms.size(), 2u);
    EXPECT_EQ(q.root->right->terms.size(), 1u);
}

TEST(EqlParserTest, NestedSequencesParseLeftToRight) {
    const Query q = parseQuery("[[Phonetic == N -> Phonetic == s] -> Phonetic == t]");
    ASSERT_EQ(q.root->kind, Node::Kind::kSequence);
    ASSERT_EQ(q.root->left->kind, Node::Kind::kSequence);
    EXPECT_EQ(label(*q.root->left->right).alternatives[0].text, "s");
    EXPECT_EQ(label(*q.root->right).alternatives[0].text, "t");
    EXPECT_EQ(q.root->operatorOffset, 34u);
}

TEST(EqlParserTest, TheFirstDepthZeroCaretSplitsBeforeAnyArrow) {
    const Query q = parseQuery("[[Phoneme == n -> Phoneme == t] ^ Syllable == S]");
    ASSERT_EQ(q.root->kind, Node::Kind::kDomination);
    EXPECT_EQ(q.root->left->kind, Node::Kind::kSequence);
}

TEST(EqlParserTest, DoubledBracketsAroundAQueryAreAllowed) {
    const Query q = parseQuery("[[Phonetic == n]]");
    ASSERT_EQ(q.root->kind, Node::Kind::kConjunction);
    EXPECT_EQ(label(*q.root).attribute, "Phonetic");
}

TEST(EqlParserTest, PositionFunctionsTakeTwoLevelsAndATruthValue) {
    const Query q = parseQuery("Start(Word, Syllable) = 1");
    const auto& t = std::get<PositionTerm>(q.root->terms.at(0).body);
    EXPECT_EQ(t.fn, PositionFn::kStart);
    EXPECT_EQ(t.outer, "Word");
    EXPECT_EQ(t.inner, "Syllable");
    EXPECT_EQ(t.innerOffset, 12u);
    EXPECT_TRUE(t.value);
    EXPECT_FALSE(
        std::get<PositionTerm>(parseQuery("Medial(Word,Syllable)==F").root->terms[0].body).value);
    EXPECT_EQ(
        std::get<PositionTerm>(parseQuery("End(Word,Syllable) = TRUE").root->terms[0].body).fn,
        PositionFn::kEnd);
}

TEST(EqlParserTest, NumTakesEveryComparison) {
    const auto op = [](const std::string& q) {
        return std::get<CountTerm>(parseQuery(q).root->terms.at(0).body).op;
    };
    EXPECT_EQ(op("Num(Word, Syllable) >= 2"), CountOp::kGreaterEqual);
    EXPECT_EQ(op("Num(Word, Syllable) > 2"), CountOp::kGreater);
    EXPECT_EQ(op("Num(Word, Syllable) <= 2"), CountOp::kLessEqual);
    EXPECT_EQ(op("Num(Word, Syllable) < 2"), CountOp::kLess);
    EXPECT_EQ(op("Num(Word, Syllable) != 2"), CountOp::kNotEqual);
    EXPECT_EQ(op("Num(Word, Syllable) = 2"), CountOp::kEqual);
    EXPECT_EQ(
        std::get<CountTerm>(parseQuery("Num(Word, Syllable) == 12").root->terms[0].body).value, 12);
}

TEST(EqlParserTest, ConjunctionMayMixLabelAndFunctionTerms) {
    const Query q = parseQuery("[Phoneme == n & Start(Syllable, Phoneme) = 1]");
    ASSERT_EQ(q.root->terms.size(), 2u);
    EXPECT_TRUE(std::holds_alternative<PositionTerm>(q.root->terms[1].body));
}

TEST(EqlParserTest, TermWithoutOperatorPointsAtTheTerm) {
    EXPECT_EQ(errorCharacter("Phonetic n"), 1);
    EXPECT_EQ(errorCharacter("[Phonetic == n & Accent]"), 18);
}

TEST(EqlParserTest, ArrowInsideAnUnbracketedSideIsRejectedWhereItStands) {
    std::string message;
    EXPECT_EQ(errorCharacter("[Phonetic == a -> Phonetic == b ^ Phoneme == c]", &message), 16);
    EXPECT_NE(message.find("'->'"), std::string::npos) << message;
}

TEST(EqlParserTest, SecondHashIsRejectedAsMultipleHashTags) {
    std::string message;
    EXPECT_EQ(errorCharacter("[#Text == more -> #Text == customers]", &message), 19);
    EXPECT_NE(message.find("multiple hash tags"), std::string::npos) << message;
}

TEST(EqlParserTest, UnclosedBracketPointsAtIt) {
    EXPECT_EQ(errorCharacter("[Phonetic == a"), 1);
    EXPECT_EQ(errorCharacter("[Phonetic == a ^ [Phoneme == b]"), 1);
}

TEST(EqlParserTest, TextAfterTheClosingBracketIsRejected) {
    EXPECT_EQ(errorCharacter("[Phonetic == a] x"), 17);
}

TEST(EqlParserTest, StrayClosingBracketIsRejected) {
    EXPECT_EQ(errorCharacter("Phonetic == a]"), 14);
}

TEST(EqlParserTest, QueryWithBracketsMustStartWithOne) {
    EXPECT_EQ(errorCharacter("Phonetic == a ^ [Word == b]"), 1);
}

TEST(EqlParserTest, UnclosedQuotePointsAtIt) {
    EXPECT_EQ(errorCharacter("Phonetic == 'abc"), 13);
}

TEST(EqlParserTest, EmptyAlternativeIsRejected) {
    EXPECT_EQ(errorCharacter("Phonetic == a |"), 15);
    EXPECT_EQ(errorCharacter("Phonetic == a || b"), 16);
}

TEST(EqlParserTest, UnquotedCaretInALabelMustBeQuoted) {
    std::string message;
    EXPECT_EQ(errorCharacter("Phonetic =~ ^a", &message), 13);
    EXPECT_NE(message.find("quote the label"), std::string::npos);
}

TEST(EqlParserTest, MissingLabelOrAttributeIsRejected) {
    EXPECT_EQ(errorCharacter("Phonetic == "), 10);
    EXPECT_EQ(errorCharacter(" == a"), 2);
    EXPECT_EQ(errorCharacter("[Phonetic == a ^ ]"), 16);
    EXPECT_EQ(errorCharacter("[]"), 2);
    EXPECT_EQ(errorCharacter("   "), 4);
}

TEST(EqlParserTest, BadFunctionsPointAtTheirFault) {
    EXPECT_EQ(errorCharacter("Foo(Word, Syllable) = 1"), 1);
    EXPECT_EQ(errorCharacter("Num(Word, Syllable) >= x"), 24);
    EXPECT_EQ(errorCharacter("Num(Word, Syllable) 2"), 21);
    EXPECT_EQ(errorCharacter("Start(Word, Syllable) = 2"), 25);
    EXPECT_EQ(errorCharacter("Start(Word) = 1"), 11);
    EXPECT_EQ(errorCharacter("Start(Word, Syllable = 1"), 6);
}

TEST(EqlParserTest, MessageShowsTheQueryWithACaretUnderTheFault) {
    std::string message;
    errorCharacter("Phonetic == a |", &message);
    EXPECT_NE(message.find("\n  Phonetic == a |\n                ^"), std::string::npos) << message;
}

}  // namespace
}  // namespace prosodb::db::eql
