// app/studio/audio_player.cpp: a QAudioSink over a buffer of the span's samples.
#include "app/studio/audio_player.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QBuffer>
#include <QMediaDevices>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "app/studio/models/waveform_pyramid.h"

namespace prosodb::studio {

AudioPlayer::AudioPlayer(QObject* parent)
    : QObject(parent), m_buffer(new QBuffer(this)), m_timer(new QTimer(this)) {
    m_timer->setInterval(30);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (auto p = position()) emit positionChanged(*p);
    });
}

AudioPlayer::~AudioPlayer() {
    stop();
}

void AudioPlayer::setSignal(std::shared_ptr<const WaveformPyramid> samples, double rateHz) {
    stop();
    m_samples = std::move(samples);
    m_rateHz = rateHz;
}

bool AudioPlayer::play(double startSeconds, double endSeconds) {
    stop();
    if (!m_samples || m_rateHz <= 0) return false;
    const std::int64_t n = m_samples->samples();
    const auto first = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor(startSeconds * m_rateHz)), 0, n);
    const auto last =
        std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(endSeconds * m_rateHz)), 0, n);
    if (last <= first) return false;
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    QAudioFormat format;
    format.setSampleRate(static_cast<int>(std::lround(m_rateHz)));
    format.setChannelCount(1);
    format.setSampleFormat(QAudioFormat::Int16);
    if (device.isNull() || !device.isFormatSupported(format)) return false;

    QByteArray pcm(static_cast<qsizetype>((last - first) * 2), Qt::Uninitialized);
    auto* out = reinterpret_cast<qint16*>(pcm.data());
    const std::span<const float> raw = m_samples->raw();
    for (std::int64_t i = first; i < last; ++i) {
        out[i - first] = static_cast<qint16>(
            std::lround(std::clamp(raw[static_cast<std::size_t>(i)], -1.0f, 1.0f) * 32767));
    }
    m_buffer->close();
    m_buffer->setData(pcm);
    m_buffer->open(QIODevice::ReadOnly);
    m_start = static_cast<double>(first) / m_rateHz;
    m_sink = std::make_unique<QAudioSink>(device, format);
    connect(m_sink.get(), &QAudioSink::stateChanged, this, [this](QAudio::State state) {
        if (state == QAudio::IdleState || state == QAudio::StoppedState) {
            QTimer::singleShot(0, this, &AudioPlayer::stop);
        }
    });
    m_sink->start(m_buffer);
    m_timer->start();
    return true;
}

void AudioPlayer::stop() {
    if (!m_sink) return;
    m_timer->stop();
    auto sink = std::move(m_sink);
    sink->disconnect(this);
    sink->stop();
    m_buffer->close();
    emit stopped();
}

bool AudioPlayer::playing() const {
    return m_sink != nullptr;
}

std::optional<double> AudioPlayer::position() const {
    if (!m_sink) return std::nullopt;
    return m_start + static_cast<double>(m_sink->processedUSecs()) / 1e6;
}

}  // namespace prosodb::studio
