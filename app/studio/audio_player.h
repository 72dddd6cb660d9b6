// app/studio/audio_player.h: plays a stretch of a bundle's samples through Qt Multimedia and
// reports the playing position, for the moving cursor.
#pragma once

#include <QObject>
#include <memory>
#include <optional>

class QAudioSink;
class QBuffer;
class QTimer;

namespace prosodb::studio {

class WaveformPyramid;

class AudioPlayer : public QObject {
    Q_OBJECT
public:
    explicit AudioPlayer(QObject* parent = nullptr);
    ~AudioPlayer() override;

    void setSignal(std::shared_ptr<const WaveformPyramid> samples, double rateHz);
    // Starts [start, end] seconds (clamped to the signal) as 16-bit mono at the signal's rate.
    // false, playing nothing, when there is no signal, the span is empty, or the system has no
    // audio output that takes the format.
    bool play(double startSeconds, double endSeconds);
    void stop();
    bool playing() const;
    // Seconds in the signal being played now; nullopt when stopped.
    std::optional<double> position() const;

signals:
    void positionChanged(double seconds);
    void stopped();

private:
    std::shared_ptr<const WaveformPyramid> m_samples;
    double m_rateHz = 0.0;
    double m_start = 0.0;
    std::unique_ptr<QAudioSink> m_sink;
    QBuffer* m_buffer;
    QTimer* m_timer;
};

}  // namespace prosodb::studio
