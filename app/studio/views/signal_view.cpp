// app/studio/views/signal_view.cpp: building the layers of a bundle and the view's keys.
#include "app/studio/views/signal_view.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>

#include "app/studio/audio_player.h"
#include "app/studio/models/corpus_session.h"
#include "app/studio/models/curve_choice.h"
#include "app/studio/models/waveform_pyramid.h"
#include "app/studio/views/boundary_editor.h"
#include "app/studio/views/layers/spectrogram_layer.h"
#include "app/studio/views/layers/tier_layer.h"
#include "app/studio/views/layers/track_layer.h"
#include "app/studio/views/layers/waveform_layer.h"
#include "app/studio/views/time_ruler.h"
#include "db/corpus.h"
#include "db/track_store.h"

namespace prosodb::studio {

namespace {

constexpr int kScrollUnits = 100000;  // Scroll bar steps over the whole signal.

}  // namespace

SignalView::SignalView(QWidget* parent)
    : QWidget(parent),
      m_header(new QLabel(this)),
      m_layers(new QVBoxLayout),
      m_scroll(new QScrollBar(Qt::Horizontal, this)),
      m_player(new AudioPlayer(this)),
      m_editor(new BoundaryEditor(this)) {
    setFocusPolicy(Qt::StrongFocus);
    m_header->setContentsMargins(4, 2, 4, 2);
    auto* stack = new QWidget;
    m_layers->setContentsMargins(0, 0, 0, 0);
    m_layers->setSpacing(1);
    stack->setLayout(m_layers);
    auto* area = new QScrollArea(this);
    area->setWidget(stack);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    area->setFocusPolicy(Qt::NoFocus);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_header);
    layout->addWidget(new TimeRuler(&m_axis, this));
    layout->addWidget(area, 1);
    layout->addWidget(m_scroll);
    m_scroll->setRange(0, 0);

    connect(&m_axis, &TimeAxis::visibleChanged, this, &SignalView::syncScrollBar);
    connect(m_scroll, &QScrollBar::valueChanged, this, [this](int value) {
        if (m_syncing || m_axis.duration() <= 0) return;
        const double length = m_axis.visible().length();
        const double start = static_cast<double>(value) / kScrollUnits * m_axis.duration();
        m_axis.setVisible({start, start + length});
    });
    connect(m_player, &AudioPlayer::positionChanged, this,
            [this](double t) { m_axis.setCursor(t); });
    connect(m_editor, &BoundaryEditor::annotationChanged, this, &SignalView::refreshAnnotation);
    // A track correction, or an undo or redo of any edit of the bundle shown: its tracks may
    // have another current version now.
    connect(m_editor, &BoundaryEditor::edited, this, [this](schema::RowId bundleId) {
        if (m_data && m_data->bundle.id == bundleId) refreshTracks();
    });
    m_editor->setLabelPrompt([this](const QString& title, const QStringList& legal,
                                    const QString& current) -> std::optional<QString> {
        bool ok = false;
        // Legal labels are offered as the only choices, so an illegal one cannot be typed.
        const QString label =
            legal.isEmpty()
                ? QInputDialog::getText(this, tr("Label"), title, QLineEdit::Normal, current, &ok)
                : QInputDialog::getItem(this, tr("Label"), title, legal,
                                        std::max(0, static_cast<int>(legal.indexOf(current))),
                                        false, &ok);
        return ok ? std::optional(label) : std::nullopt;
    });
    m_header->setText(tr("No bundle open: pick one in the corpus browser or open a query hit."));
}

SignalView::~SignalView() = default;

const std::vector<std::string> SignalView::kDefaultCurves = {
    "f0", "intensity", "*.lip_aperture", "*.jaw_opening", "param:OPEN_JAW", "param:ORB_ORIS"};

void SignalView::setCurvePatterns(std::vector<std::string> patterns) {
    m_curvePatterns = std::move(patterns);
    if (m_data) setBundle(*m_data);
}

void SignalView::clearLayers() {
    for (QWidget* w : m_owned) delete w;
    m_owned.clear();
    m_tracks.clear();
    m_tiers.clear();
    m_waveform = nullptr;
    m_spectrogram = nullptr;
}

void SignalView::clear() {
    m_editor->setBundle(nullptr, {});
    clearLayers();
    m_player->setSignal(nullptr, 0);
    m_pyramid.reset();
    m_data.reset();
    m_axis.reset(0);
    m_header->setText(tr("No bundle open."));
}

void SignalView::setBundle(BundleData bundleData) {
    m_editor->setBundle(nullptr, {});
    clearLayers();
    m_data = std::make_unique<BundleData>(std::move(bundleData));
    const BundleData& d = *m_data;
    const double rate = d.bundle.sampleRate;
    m_pyramid = std::make_shared<const WaveformPyramid>(d.mono);
    m_player->setSignal(m_pyramid, rate);
    m_axis.reset(d.bundle.durationSeconds());

    QString header = tr("<b>%1/%2</b> — %3 s, %4 Hz")
                         .arg(QString::fromStdString(d.bundle.sessionName),
                              QString::fromStdString(d.bundle.name))
                         .arg(d.bundle.durationSeconds(), 0, 'f', 3)
                         .arg(rate, 0, 'f', 0);
    if (!d.mediaWarning.empty())
        header += tr(" — <span style='color:#b00020'>%1</span>")
                      .arg(QString::fromStdString(d.mediaWarning).toHtmlEscaped());
    m_header->setText(header);

    auto add = [this](QWidget* w) {
        m_layers->addWidget(w);
        m_owned.push_back(w);
    };
    m_waveform = new WaveformLayer(&m_axis);
    m_waveform->setSignal(m_pyramid, rate);
    add(m_waveform);
    m_spectrogram = new SpectrogramLayer(&m_axis);
    add(m_spectrogram);
    m_spectrogram->setSettings(m_spectrogramSettings);
    m_spectrogram->setSignal(m_pyramid, rate);
    auto optionalTrack = [&d](const char* name) -> std::optional<schema::Track> {
        if (const schema::Track* t = d.track(name)) return *t;
        return std::nullopt;
    };
    m_spectrogram->setFormants(optionalTrack("fm"));
    m_spectrogram->setPitch(optionalTrack("f0"));
    m_spectrogram->setIntensity(optionalTrack("intensity"));
    m_spectrogram->setShowFormants(m_showFormants);
    m_spectrogram->setShowPitch(m_showPitch);
    for (TrackLayer* layer : makeCurveLayers(
             &m_axis, d.tracks, chooseCurves(availableCurves(d.tracks), m_curvePatterns))) {
        layer->setEditor(m_editor);
        m_tracks.push_back(layer);
        add(layer);
    }
    buildTiers();
    syncScrollBar();
}

void SignalView::setSpectrogramSettings(const SpectrogramSettings& settings) {
    m_spectrogramSettings = settings;
    if (m_spectrogram) m_spectrogram->setSettings(settings);
}

void SignalView::setShowFormants(bool on) {
    m_showFormants = on;
    if (m_spectrogram) m_spectrogram->setShowFormants(on);
}

void SignalView::setShowPitchOnSpectrogram(bool on) {
    m_showPitch = on;
    if (m_spectrogram) m_spectrogram->setShowPitch(on);
}

// ITEM levels above the levels that carry time, each group in definition order.
void SignalView::buildTiers() {
    const BundleData& d = *m_data;
    std::vector<QString> order;
    for (bool timed : {false, true}) {
        for (const schema::LevelDef& level : d.definitions.levels) {
            if ((level.type != schema::LevelType::kItem) != timed) continue;
            auto* tier = new TierLayer(&m_axis, level, d.annotation, d.bundle.sampleRate);
            if (tier->items().empty()) {
                delete tier;
                continue;
            }
            tier->setEditor(m_editor);
            m_tiers.push_back(tier);
            m_layers->addWidget(tier);
            m_owned.push_back(tier);
            order.push_back(tier->level());
        }
    }
    m_editor->setBundle(m_data.get(), std::move(order));
}

void SignalView::refreshAnnotation(const schema::Annotation& annotation) {
    if (!m_data) return;
    m_data->annotation = annotation;
    for (TierLayer* tier : m_tiers) tier->setAnnotation(annotation);
    const bool missing = std::any_of(
        annotation.items.begin(), annotation.items.end(), [this](const schema::Item& i) {
            const schema::LevelDef* def = m_data->definitions.findLevel(i.level);
            return def && def->type != schema::LevelType::kItem &&
                   !tier(QString::fromStdString(i.level));
        });
    if (!missing) return;
    // The tier may be the one whose mouse handler made this edit, so the tiers are rebuilt later.
    QMetaObject::invokeMethod(
        this,
        [this] {
            if (!m_data) return;
            for (TierLayer* t : m_tiers) {
                std::erase(m_owned, static_cast<QWidget*>(t));
                t->deleteLater();
            }
            m_tiers.clear();
            buildTiers();
        },
        Qt::QueuedConnection);
}

TierLayer* SignalView::tier(const QString& level) const {
    for (TierLayer* t : m_tiers) {
        if (t->level() == level) return t;
    }
    return nullptr;
}

void SignalView::showSpan(double startSeconds, double endSeconds) {
    if (endSeconds < startSeconds) std::swap(startSeconds, endSeconds);
    m_axis.setSelection(TimeSpan{startSeconds, endSeconds});
    const double margin = std::max((endSeconds - startSeconds) / 4, 0.02);
    m_axis.setVisible({startSeconds - margin, endSeconds + margin});
}

bool SignalView::waitForTiles(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    if (m_spectrogram) m_spectrogram->requestVisibleTiles();
    while (m_spectrogram && m_spectrogram->pendingTiles() > 0) {
        if (timer.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

bool SignalView::play(double startSeconds, double endSeconds) {
    return m_player->play(startSeconds, endSeconds);
}

void SignalView::syncScrollBar() {
    m_syncing = true;
    const double duration = m_axis.duration();
    if (duration <= 0) {
        m_scroll->setRange(0, 0);
    } else {
        const TimeSpan v = m_axis.visible();
        const int page = static_cast<int>(std::lround(v.length() / duration * kScrollUnits));
        m_scroll->setRange(0, kScrollUnits - page);
        m_scroll->setPageStep(std::max(1, page));
        m_scroll->setSingleStep(std::max(1, page / 10));
        m_scroll->setValue(static_cast<int>(std::lround(v.start / duration * kScrollUnits)));
    }
    m_syncing = false;
}

void SignalView::refreshTracks() {
    CorpusSession* session = m_editor->session();
    db::Corpus* corpus = session ? session->corpus() : nullptr;
    if (!m_data || !corpus) return;
    // The listing carries each current version without the values: a boundary edit reads no
    // track.
    std::map<std::string, std::int64_t> versions;
    for (const db::TrackSummary& s : corpus->tracks().list(m_data->bundle.id))
        versions[s.name] = s.version;
    for (schema::Track& track : m_data->tracks) {
        const auto it = versions.find(track.name);
        if (it == versions.end() || it->second == track.version) continue;
        auto current = corpus->tracks().find(m_data->bundle.id, track.name);
        if (!current) continue;
        track = std::move(*current);
        for (TrackLayer* layer : m_tracks)
            if (layer->track().name == track.name) layer->setTrack(track);
    }
}

void SignalView::keyPressEvent(QKeyEvent* event) {
    // Frames selected in a track layer take Delete before the preselected boundary.
    for (TrackLayer* layer : m_tracks) {
        if (layer->handleKey(*event)) {
            event->accept();
            return;
        }
    }
    if (m_editor->handleKey(*event, m_axis.cursor())) {
        event->accept();
        return;
    }
    const TimeSpan v = m_axis.visible();
    switch (event->key()) {
        case Qt::Key_W:
            m_axis.zoom(0.5);
            break;
        case Qt::Key_S:
            m_axis.zoom(2.0);
            break;
        case Qt::Key_A:
            m_axis.scroll(-0.25);
            break;
        case Qt::Key_D:
            m_axis.scroll(0.25);
            break;
        case Qt::Key_E:
            m_axis.zoomToSelection();
            break;
        case Qt::Key_Q:
            m_axis.showAll();
            break;
        case Qt::Key_Space:
            play(v.start, v.end);
            break;
        case Qt::Key_C:
            if (auto sel = m_axis.selection()) play(sel->start, sel->end);
            break;
        case Qt::Key_F:
            play(0, m_axis.duration());
            break;
        case Qt::Key_Escape:
            m_player->stop();
            break;
        default:
            QWidget::keyPressEvent(event);
            return;
    }
    event->accept();
}

}  // namespace prosodb::studio
