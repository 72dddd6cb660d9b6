// tests/studio/panels/query_bar_test.cpp: history, completion and error marking of the EQL bar.
#include "app/studio/panels/query_bar.h"

#include <QLineEdit>

#include <gtest/gtest.h>

#include "tests/studio/qt_app.h"

namespace prosodb::studio {
namespace {

class QueryBarTest : public ::testing::Test {
protected:
    void SetUp() override { testing::ensureQtApp(); }
};

TEST_F(QueryBarTest, EnterAddsTheQueryToTheHistoryOnceAndUpStepsBack) {
    QueryBar bar;
    int requested = 0;
    QObject::connect(&bar, &QueryBar::queryRequested, [&](const QString&) { ++requested; });
    for (const char* q : {"Phonetic == n", "Phonetic == n", "Word == C"}) {
        bar.setText(QString::fromLatin1(q));
        testing::pressKey(bar.lineEdit(), Qt::Key_Return, "\r");
    }
    EXPECT_EQ(requested, 3);
    EXPECT_EQ(bar.history(), (QStringList{"Phonetic == n", "Word == C"}));
    testing::pressKey(bar.lineEdit(), Qt::Key_Up);
    EXPECT_EQ(bar.text(), "Word == C");
    testing::pressKey(bar.lineEdit(), Qt::Key_Up);
    EXPECT_EQ(bar.text(), "Phonetic == n");
    testing::pressKey(bar.lineEdit(), Qt::Key_Down);
    testing::pressKey(bar.lineEdit(), Qt::Key_Down);
    EXPECT_EQ(bar.text(), "");
}

TEST_F(QueryBarTest, CompletionOffersTheNamesStartingWithTheWordUnderTheCursor) {
    QueryBar bar;
    bar.setVocabulary({"Phonetic", "Phoneme", "Word", "Syllable"});
    bar.setText("[Syllable == S ^ Pho");
    EXPECT_EQ(bar.completionsAt(static_cast<int>(bar.text().size())),
              (QStringList{"Phoneme", "Phonetic"}));
    EXPECT_EQ(bar.completionsAt(3), (QStringList{"Syllable"}));  // The "Sy" of "[Sy".
    EXPECT_TRUE(bar.completionsAt(0).isEmpty());
}

TEST_F(QueryBarTest, AnErrorMarksItsCharacterUntilTheTextChanges) {
    QueryBar bar;
    bar.setText("Phonetic == n & Bogus == x");
    bar.showError("unknown attribute Bogus", 17);
    EXPECT_EQ(bar.errorCharacter(), 17);
    EXPECT_EQ(bar.errorText(), "unknown attribute Bogus");
    EXPECT_EQ(bar.lineEdit()->cursorPosition(), 16);
    testing::pressKey(bar.lineEdit(), Qt::Key_X, "x");
    EXPECT_EQ(bar.errorCharacter(), 0);
    EXPECT_TRUE(bar.errorText().isEmpty());
}

TEST_F(QueryBarTest, AnErrorBeyondTheTextMarksNothing) {
    QueryBar bar;
    bar.setText("abc");
    bar.showError("something", 40);
    EXPECT_EQ(bar.errorCharacter(), 0);
    EXPECT_EQ(bar.errorText(), "something");
}

}  // namespace
}  // namespace prosodb::studio
