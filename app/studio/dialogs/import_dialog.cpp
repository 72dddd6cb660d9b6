// app/studio/dialogs/import_dialog.cpp: a form per kind of import.
#include "app/studio/dialogs/import_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace prosodb::studio {

namespace {

QString joinPaths(const std::vector<std::filesystem::path>& paths) {
    QStringList list;
    for (const auto& p : paths) list << QString::fromStdString(p.string());
    return list.join(QStringLiteral("; "));
}

std::vector<std::filesystem::path> splitPaths(const QString& text) {
    std::vector<std::filesystem::path> out;
    for (const QString& p : text.split(u';', Qt::SkipEmptyParts)) {
        const QString t = p.trimmed();
        if (!t.isEmpty()) out.emplace_back(t.toStdString());
    }
    return out;
}

std::vector<std::string> splitWords(const QString& text) {
    std::vector<std::string> out;
    for (const QString& w : text.split(u',', Qt::SkipEmptyParts)) {
        const QString t = w.trimmed();
        if (!t.isEmpty()) out.push_back(t.toStdString());
    }
    return out;
}

QString joinWords(const std::vector<std::string>& words) {
    QStringList list;
    for (const std::string& w : words) list << QString::fromStdString(w);
    return list.join(QStringLiteral(", "));
}

QString filesLabel(ImportKind kind) {
    switch (kind) {
        case ImportKind::kAudio:
            return ImportDialog::tr("Audio files");
        case ImportKind::kEmuDb:
            return ImportDialog::tr("emuDB folder");
        case ImportKind::kTextGrid:
            return ImportDialog::tr("TextGrid files");
        case ImportKind::kMocap:
            return ImportDialog::tr("C3D or TRC files");
        case ImportKind::kFestival:
            return ImportDialog::tr("Text files (one utterance a line)");
    }
    return {};
}

QString filesFilter(ImportKind kind) {
    switch (kind) {
        case ImportKind::kAudio:
            return ImportDialog::tr("Audio (*.wav *.flac *.aiff *.aif *.ogg);;All files (*)");
        case ImportKind::kTextGrid:
            return ImportDialog::tr("TextGrids (*.TextGrid *.textgrid);;All files (*)");
        case ImportKind::kMocap:
            return ImportDialog::tr("Motion capture (*.c3d *.trc);;All files (*)");
        case ImportKind::kFestival:
            return ImportDialog::tr("Text (*.txt);;All files (*)");
        case ImportKind::kEmuDb:
            return {};
    }
    return {};
}

}  // namespace

ImportDialog::ImportDialog(ImportKind kind, QWidget* parent)
    : QDialog(parent),
      m_kind(kind),
      m_files(new QLineEdit),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(importTitle(kind));
    auto* form = new QFormLayout;
    auto* filesRow = new QHBoxLayout;
    auto* browseButton = new QPushButton(tr("Browse…"));
    filesRow->addWidget(m_files, 1);
    filesRow->addWidget(browseButton);
    form->addRow(filesLabel(kind), filesRow);
    const auto line = [&](QLineEdit*& edit, const QString& label, const QString& placeholder = {}) {
        edit = new QLineEdit;
        edit->setPlaceholderText(placeholder);
        form->addRow(label, edit);
    };
    if (kind == ImportKind::kMocap) {
        line(m_bundle, tr("Bundle"), tr("required"));
        line(m_session, tr("Session of the bundle"), tr("any, when the name is unique"));
        m_offset = new QDoubleSpinBox;
        m_offset->setRange(-1e6, 1e6);
        m_offset->setDecimals(4);
        m_offset->setSuffix(tr(" s"));
        form->addRow(tr("First frame at"), m_offset);
    } else if (kind != ImportKind::kEmuDb) {
        line(m_session, tr("Session"));
    }
    if (kind == ImportKind::kAudio || kind == ImportKind::kFestival) {
        line(m_speaker, tr("Speaker of a new session"), tr("none"));
        line(m_condition, tr("Condition of a new session"), tr("normal"));
    }
    if (kind == ImportKind::kTextGrid) {
        line(m_tierMap, tr("Tier mapping"),
             tr("TIER=LEVEL or TIER=LEVEL:ATTRIBUTE, comma-separated"));
        line(m_audio, tr("Audio for new bundles"), tr("<stem>.wav beside each TextGrid"));
    }
    if (kind == ImportKind::kFestival) line(m_voice, tr("Voice"), tr("Festival's default"));
    if (kind == ImportKind::kAudio || kind == ImportKind::kEmuDb || kind == ImportKind::kFestival) {
        m_embed = new QCheckBox(tr("Store the audio inside the corpus"));
        form->addRow(QString(), m_embed);
    }
    if (kind == ImportKind::kEmuDb) {
        m_tracks = new QCheckBox(tr("Import the SSFF tracks"));
        form->addRow(QString(), m_tracks);
    }
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_buttons);
    ImportRequest defaults;
    defaults.kind = kind;
    if (kind == ImportKind::kMocap)
        defaults.session.clear();  // As `prosodb import mocap`: any session.
    setRequest(defaults);
    connect(browseButton, &QPushButton::clicked, this, &ImportDialog::browse);
    connect(m_files, &QLineEdit::textChanged, this, &ImportDialog::update);
    if (m_bundle) connect(m_bundle, &QLineEdit::textChanged, this, &ImportDialog::update);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(620, sizeHint().height());
}

ImportRequest ImportDialog::request() const {
    ImportRequest r;
    r.kind = m_kind;
    r.files = splitPaths(m_files->text());
    r.session = m_session ? m_session->text().trimmed().toStdString() : std::string();
    if (m_speaker) r.speaker = m_speaker->text().trimmed().toStdString();
    if (m_condition) r.condition = m_condition->text().trimmed().toStdString();
    if (m_embed) r.embed = m_embed->isChecked();
    if (m_tracks) r.tracks = m_tracks->isChecked();
    if (m_tierMap) r.tierMap = splitWords(m_tierMap->text());
    if (m_audio) r.audio = splitPaths(m_audio->text());
    if (m_bundle) r.bundle = m_bundle->text().trimmed().toStdString();
    if (m_offset) r.offset = m_offset->value();
    if (m_voice) r.voice = m_voice->text().trimmed().toStdString();
    return r;
}

void ImportDialog::setRequest(const ImportRequest& r) {
    m_files->setText(joinPaths(r.files));
    if (m_session) m_session->setText(QString::fromStdString(r.session));
    if (m_speaker) m_speaker->setText(QString::fromStdString(r.speaker));
    if (m_condition) m_condition->setText(QString::fromStdString(r.condition));
    if (m_embed) m_embed->setChecked(r.embed);
    if (m_tracks) m_tracks->setChecked(r.tracks);
    if (m_tierMap) m_tierMap->setText(joinWords(r.tierMap));
    if (m_audio) m_audio->setText(joinPaths(r.audio));
    if (m_bundle) m_bundle->setText(QString::fromStdString(r.bundle));
    if (m_offset) m_offset->setValue(r.offset);
    if (m_voice) m_voice->setText(QString::fromStdString(r.voice));
    update();
}

bool ImportDialog::acceptable() const {
    const ImportRequest r = request();
    if (r.files.empty()) return false;
    if (m_kind == ImportKind::kEmuDb && r.files.size() != 1) return false;
    return m_kind != ImportKind::kMocap || !r.bundle.empty();
}

void ImportDialog::browse() {
    QStringList chosen;
    if (m_kind == ImportKind::kEmuDb) {
        const QString dir = QFileDialog::getExistingDirectory(this, filesLabel(m_kind));
        if (!dir.isEmpty()) chosen << dir;
    } else {
        chosen =
            QFileDialog::getOpenFileNames(this, filesLabel(m_kind), QString(), filesFilter(m_kind));
    }
    if (!chosen.isEmpty()) m_files->setText(chosen.join(QStringLiteral("; ")));
}

void ImportDialog::update() {
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(acceptable());
}

}  // namespace prosodb::studio
