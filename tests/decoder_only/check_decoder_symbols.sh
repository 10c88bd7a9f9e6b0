#!/usr/bin/env bash
# Checks the decoder-only archive: it defines the decoder's API, and no symbol of the encoder
# (encoding, rate control, PCA, DD fitting, stream writing), and it needs no Draco encoder.
# usage: check_decoder_symbols.sh libddcodec_decoder.a [nm]
set -uo pipefail
archive="$1"
nm="${2:-nm}"
[ -n "$nm" ] || nm=nm
[ -f "$archive" ] || { echo "decoder symbols: no archive at $archive"; exit 1; }

defined="$("$nm" -C --defined-only "$archive" | sed -n 's/^[0-9a-f]* [TWBDRV] //p')"
undefined="$("$nm" -C -u "$archive" | sed -n 's/^ *U //p')"
failures=0

for api in 'ddc::Decode(' 'ddc::DecodeFrames(' 'ddc::PeekStreamInfo(' 'ddc::FrameDecoder::Open('; do
  if ! grep -qF "$api" <<<"$defined"; then
    echo "decoder symbols: $archive does not define $api"
    failures=$((failures + 1))
  fi
done

# Names the encoder's layers define (codec_enc, pca_enc, laplacian_fit, bitstream_enc,
# connectivity_enc); Dequantize* and *Decoder* are the decoder's own.
encoder_names='ddc::(.*::)?(Encode[A-Za-z]*|[A-Za-z]*Encoder[A-Za-z]*|RateControl[A-Za-z]*|RateMeasure[A-Za-z]*|EncoderOptions|EncodeStats|Quantize([A-Z][A-Za-z]*)?|Fit[A-Za-z]*Dd|Compute[A-Za-z]*Pca|ContainerWriter|SelectAnchors|StreamMetadata)([(<:]|$)'
if leaked="$(grep -E "$encoder_names" <<<"$defined" | grep -vE '^(ddc::Result<|std::)')"; then
  echo "decoder symbols: $archive defines encoder symbols:"
  echo "$leaked" | head -20
  failures=$((failures + 1))
fi
if drawn="$(grep -E 'draco::[A-Za-z:]*Encoder' <<<"$undefined")"; then
  echo "decoder symbols: $archive needs Draco's encoder:"
  echo "$drawn" | head -20
  failures=$((failures + 1))
fi

if [ $failures -gt 0 ]; then exit 1; fi
echo "decoder symbols: $(wc -l <<<"$defined") defined, none of the encoder's"
