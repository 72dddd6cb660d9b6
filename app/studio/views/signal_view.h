// app/studio/views/signal_view.h: one bundle on one shared time axis: ruler, waveform, spectrogram,
// F0 and intensity, then the ITEM levels and the SEGMENT and EVENT levels as tiers.
#pragma once

#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/models/bundle_data.h"
#include "app/studio/models/spectrogram_tile.h"
#include "app/studio/models/time_axis.h"

class QLabel;
class QScrollBar;
class QVBoxLayout;

namespace prosodb::studio {

class AudioPlayer;
class BoundaryEditor;
class SpectrogramLayer;
class TierLayer;
class TrackLayer;
class WaveformLayer;
class WaveformPyramid;

// Keys (the EMU-webApp's): w zoom in, s zoom out, a scroll left, d scroll right, e zoom to the
// selection, q show all, Space play the view, c play the selection, f play the file, Esc stop;
// and the editing keys of BoundaryEditor::handleKey, which does the editing.
class SignalView : public QWidget {
    Q_OBJECT
public:
    explicit SignalView(QWidget* parent = nullptr);
    ~SignalView() override;

    // Replaces the layers with the bundle's and shows all of it.
    void setBundle(BundleData bundleData);

    // Which of the bundle's tracks are drawn as curves (curve_choice.h patterns: "f0",
    // "param:*", "*.lip_aperture"); the default is kDefaultCurves. Re-lays the open bundle.
    void setCurvePatterns(std::vector<std::string> patterns);
    const std::vector<std::string>& curvePatterns() const { return m_curvePatterns; }
    // F0 and intensity, the derived lip and jaw measures, and the fitted jaw opening and lip
    // rounding.
    static const std::vector<std::string> kDefaultCurves;
    void clear();

    // The spectrogram's settings, applied to the open bundle at once and kept for the next.
    void setSpectrogramSettings(const SpectrogramSettings& settings);
    const SpectrogramSettings& spectrogramSettings() const { return m_spectrogramSettings; }
    // The bundle's formant track (fm) as red dots over the spectrogram (on by default), and its
    // f0 track as a blue line on its own scale (off by default); kept for the next bundle.
    void setShowFormants(bool on);
    void setShowPitchOnSpectrogram(bool on);
    bool showFormants() const { return m_showFormants; }
    bool showPitchOnSpectrogram() const { return m_showPitch; }

    const BundleData* bundle() const { return m_data.get(); }

    // Selects [start, end] seconds and shows it with a quarter of its length either side.
    void showSpan(double startSeconds, double endSeconds);

    TimeAxis* axis() { return &m_axis; }
    WaveformLayer* waveform() const { return m_waveform; }
    SpectrogramLayer* spectrogram() const { return m_spectrogram; }
    const std::vector<TrackLayer*>& trackLayers() const { return m_tracks; }
    const std::vector<TierLayer*>& tiers() const { return m_tiers; }
    TierLayer* tier(const QString& level) const;
    AudioPlayer* player() const { return m_player; }
    // Edits the open bundle once it has a session (BoundaryEditor::setSession).
    BoundaryEditor* editor() const { return m_editor; }

    // Shows the bundle's annotation as stored now: the tiers take their items again, keeping the
    // view; a level that gains its first items gets its tier on the next turn of the event loop.
    void refreshAnnotation(const schema::Annotation& annotation);
    // Shows the current version of each of the bundle's tracks (after a track correction, an
    // undo or a redo), in the layers that draw them; nothing when no corpus is open.
    void refreshTracks();

    // Waits (running the event loop) until background spectrogram tiles for the view are
    // done, at most timeoutMs; true when they are.
    bool waitForTiles(int timeoutMs);

    // Plays [start, end] seconds of the bundle's audio; false when there is no audio or no
    // output device.
    bool play(double startSeconds, double endSeconds);

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void syncScrollBar();
    void clearLayers();
    void buildTiers();

    TimeAxis m_axis;
    std::unique_ptr<BundleData> m_data;
    std::shared_ptr<const WaveformPyramid> m_pyramid;
    QLabel* m_header;
    QVBoxLayout* m_layers;
    QScrollBar* m_scroll;
    WaveformLayer* m_waveform = nullptr;
    SpectrogramLayer* m_spectrogram = nullptr;
    std::vector<TrackLayer*> m_tracks;
    std::vector<std::string> m_curvePatterns = kDefaultCurves;
    SpectrogramSettings m_spectrogramSettings;
    bool m_showFormants = true;
    bool m_showPitch = false;
    std::vector<TierLayer*> m_tiers;
    std::vector<QWidget*> m_owned;  // Every layer below the ruler, deleted on clear.
    AudioPlayer* m_player;
    BoundaryEditor* m_editor;
    bool m_syncing = false;
};

}  // namespace prosodb::studio
