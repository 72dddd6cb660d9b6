// app/studio/panels/query_bar.cpp: EQL entry, completion, history and error marking.
#include "app/studio/panels/query_bar.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QInputMethodEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStringListModel>
#include <QTextCharFormat>
#include <QVBoxLayout>
#include <algorithm>

namespace prosodb::studio {

namespace {

bool isWordChar(QChar c) {
    return c.isLetterOrNumber() || c == u'_';
}

}  // namespace

QueryBar::QueryBar(QWidget* parent)
    : QWidget(parent),
      m_edit(new QLineEdit(this)),
      m_error(new QLabel(this)),
      m_completer(new QCompleter(this)),
      m_words(new QStringListModel(this)) {
    m_edit->setPlaceholderText(tr("EQL query, e.g. [Syllable == S ^ #Phoneme =~ ^a]"));
    m_edit->setClearButtonEnabled(true);
    QFont mono = m_edit->font();
    mono.setFamily(QStringLiteral("monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    m_edit->setFont(mono);
    auto* run = new QPushButton(tr("Run"), this);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setVisible(false);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_completer->setModel(m_words);
    m_completer->setCaseSensitivity(Qt::CaseInsensitive);
    m_completer->setCompletionMode(QCompleter::PopupCompletion);
    m_completer->setWidget(m_edit);

    auto* line = new QHBoxLayout;
    line->setContentsMargins(0, 0, 0, 0);
    line->addWidget(new QLabel(tr("Query"), this));
    line->addWidget(m_edit, 1);
    line->addWidget(run);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 2);
    layout->setSpacing(2);
    layout->addLayout(line);
    layout->addWidget(m_error);

    m_edit->installEventFilter(this);
    connect(m_edit, &QLineEdit::returnPressed, this, &QueryBar::submit);
    connect(run, &QPushButton::clicked, this, &QueryBar::submit);
    connect(m_edit, &QLineEdit::textEdited, this, [this] {
        clearError();
        updateCompletion();
    });
    connect(m_completer, qOverload<const QString&>(&QCompleter::activated), this,
            &QueryBar::insertCompletion);
}

QString QueryBar::text() const {
    return m_edit->text();
}

void QueryBar::setText(const QString& text) {
    clearError();
    m_edit->setText(text);
}

void QueryBar::setVocabulary(QStringList words) {
    words.removeDuplicates();
    words.sort(Qt::CaseInsensitive);
    m_words->setStringList(words);
}

QStringList QueryBar::vocabulary() const {
    return m_words->stringList();
}

int QueryBar::wordStart(int cursor) const {
    const QString t = m_edit->text();
    int start = std::min(cursor, static_cast<int>(t.size()));
    while (start > 0 && isWordChar(t[start - 1])) --start;
    return start;
}

QStringList QueryBar::completionsAt(int cursor) const {
    const QString prefix = m_edit->text().mid(wordStart(cursor), cursor - wordStart(cursor));
    QStringList out;
    if (prefix.isEmpty()) return out;
    for (const QString& w : m_words->stringList()) {
        if (w.startsWith(prefix, Qt::CaseInsensitive) && w.size() > prefix.size()) out.push_back(w);
    }
    return out;
}

void QueryBar::updateCompletion() {
    const int cursor = m_edit->cursorPosition();
    const int start = wordStart(cursor);
    const QString prefix = m_edit->text().mid(start, cursor - start);
    // Labels after an operator are the user's own words: complete only names, never values.
    const QString before = m_edit->text().left(start).trimmed();
    const bool afterOperator =
        before.endsWith(u'=') || before.endsWith(u'~') || before.endsWith(u'|');
    if (prefix.isEmpty() || afterOperator || completionsAt(cursor).isEmpty()) {
        m_completer->popup()->hide();
        return;
    }
    m_completer->setCompletionPrefix(prefix);
    const int x = m_edit->fontMetrics().horizontalAdvance(m_edit->text().left(start)) + 4;
    const QRect rect(x, 0, m_completer->popup()->sizeHintForColumn(0) + 24, m_edit->height());
    m_completer->complete(rect);
}

void QueryBar::insertCompletion(const QString& word) {
    const int cursor = m_edit->cursorPosition();
    const int start = wordStart(cursor);
    QString t = m_edit->text();
    t.replace(start, cursor - start, word);
    m_edit->setText(t);
    m_edit->setCursorPosition(start + static_cast<int>(word.size()));
}

void QueryBar::submit() {
    const QString eql = m_edit->text().trimmed();
    if (eql.isEmpty()) return;
    if (m_history.isEmpty() || m_history.back() != eql) m_history.push_back(eql);
    while (m_history.size() > kHistoryLimit) m_history.pop_front();
    m_historyPos = static_cast<int>(m_history.size());
    emit queryRequested(eql);
}

void QueryBar::stepHistory(int direction) {
    if (m_history.isEmpty()) return;
    m_historyPos = std::clamp(m_historyPos + direction, 0, static_cast<int>(m_history.size()));
    setText(m_historyPos < m_history.size() ? m_history[m_historyPos] : QString());
}

void QueryBar::showError(const QString& message, int character) {
    m_errorCharacter = character > 0 && character <= m_edit->text().size() ? character : 0;
    m_error->setText(message);
    m_error->setVisible(true);
    if (m_errorCharacter > 0) m_edit->setCursorPosition(m_errorCharacter - 1);
    applyErrorFormat();
}

void QueryBar::clearError() {
    if (m_errorCharacter == 0 && !m_error->isVisible()) return;
    m_errorCharacter = 0;
    m_error->clear();
    m_error->setVisible(false);
    applyErrorFormat();
}

QString QueryBar::errorText() const {
    return m_error->text();
}

// QLineEdit draws text formats only as input-method attributes; an empty pre-edit string
// carries them without changing the text.
void QueryBar::applyErrorFormat() {
    QList<QInputMethodEvent::Attribute> attributes;
    if (m_errorCharacter > 0) {
        QTextCharFormat format;
        format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        format.setUnderlineColor(QColor(0xb0, 0x00, 0x20));
        format.setForeground(QColor(0xb0, 0x00, 0x20));
        format.setFontWeight(QFont::Bold);
        const int at = m_errorCharacter - 1 - m_edit->cursorPosition();
        attributes << QInputMethodEvent::Attribute(QInputMethodEvent::TextFormat, at, 1, format);
    }
    QInputMethodEvent event(QString(), attributes);
    QCoreApplication::sendEvent(m_edit, &event);
}

bool QueryBar::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_edit && event->type() == QEvent::KeyPress &&
        !m_completer->popup()->isVisible()) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Up || key->key() == Qt::Key_Down) {
            stepHistory(key->key() == Qt::Key_Up ? -1 : 1);
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace prosodb::studio
