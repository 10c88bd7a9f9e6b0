#!/usr/bin/env bash
# Checks that dependencies between modules point one way, by reading #include lines:
# each module may include only the modules listed for it, decoders never include encoder
# headers, public headers include only public headers and the standard library, and apps
# and the WebAssembly binding (web/) use only the public API. Exit status 1 lists every violation.
set -uo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root" || exit 2

# module -> the project include prefixes it may use (besides its own folder).
declare -A allowed=(
  [base]="ddcodec/"
  [bitstream]="base/ ddcodec/status.h ddcodec/export.h"
  [mesh]="base/ ddcodec/"
  [metrics]="base/ ddcodec/"
  [laplacian]="base/ ddcodec/status.h ddcodec/export.h ddcodec/laplacian_kind.h"
  [pca]="base/ bitstream/ ddcodec/status.h ddcodec/export.h ddcodec/animation.h"
  [connectivity]="base/ bitstream/ ddcodec/status.h ddcodec/export.h"
  [processing]="base/ laplacian/ ddcodec/"
  [codec]="base/ bitstream/ pca/ laplacian/ connectivity/ mesh/ metrics/ ddcodec/"
  [apps]="ddcodec/"
  [web]="ddcodec/"           # the WebAssembly binding: the public API only
)
project_prefixes="base/ bitstream/ mesh/ metrics/ laplacian/ pca/ connectivity/ processing/ codec/ ddcodec/ apps/ tests/"

violations=0
report() { echo "layering: $1"; violations=$((violations + 1)); }

for module in "${!allowed[@]}"; do
  [ -d "$module" ] || continue
  while IFS= read -r file; do
    while IFS= read -r inc; do
      ok=0
      is_project=0
      for p in $project_prefixes; do [[ "$inc" == "$p"* ]] && is_project=1; done
      [ $is_project -eq 0 ] && continue
      [[ "$inc" == "$module/"* ]] && ok=1
      for a in ${allowed[$module]}; do [[ "$inc" == "$a"* ]] && ok=1; done
      [ $ok -eq 1 ] || report "$file includes \"$inc\" ($module may use: ${allowed[$module]})"
      if [[ "$file" == *_decoder.* && "$inc" == *_encoder.h ]]; then
        report "$file is decoder code but includes encoder header \"$inc\""
      fi
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
  done < <(find "$module" -name '*.h' -o -name '*.cc' | sort)
done

# The decoder's layers (what libddcodec_decoder.a is made of, CMakeLists.txt) never include a
# header of the encoder's layers: every layer's sources are read from the ddc_add_layer()
# calls in the module CMakeLists.txt files, so decoder.cc or container_reader.cc count as
# decoder code although their names carry no _decoder suffix.
decoder_layers=" base bitstream pca laplacian connectivity codec_dec "
declare -A layer_of=()
for cmake in */CMakeLists.txt; do
  module="${cmake%/CMakeLists.txt}"
  layer=""
  while IFS= read -r line; do
    if [[ "$line" =~ ddc_add_layer\(NAME[[:space:]]+([a-z_]+) ]]; then layer="${BASH_REMATCH[1]}"; fi
    for word in $line; do
      word="${word%)}"
      [[ -n "$layer" && "$word" == *.cc ]] && layer_of["$module/$word"]="$layer"
    done
  done < "$cmake"
done
for source in "${!layer_of[@]}"; do
  [[ "$decoder_layers" == *" ${layer_of[$source]} "* ]] || continue
  header="${source%.cc}.h"
  for file in "$source" "$header"; do
    [ -f "$file" ] || continue
    while IFS= read -r inc; do
      included_source="${inc%.h}.cc"
      included_layer="${layer_of[$included_source]:-}"
      if [[ -n "$included_layer" && "$decoder_layers" != *" $included_layer "* ]]; then
        report "$file is in the decoder's layer ${layer_of[$source]} but includes \"$inc\" (layer $included_layer)"
      fi
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
  done
done
if [ ${#layer_of[@]} -eq 0 ]; then report "no ddc_add_layer() sources found in */CMakeLists.txt"; fi

# Public headers: only other public headers and standard headers.
for file in include/ddcodec/*.h; do
  while IFS= read -r inc; do
    [[ "$inc" == ddcodec/* ]] || report "public header $file includes \"$inc\""
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
  if grep -nE '#[[:space:]]*include[[:space:]]*<(Eigen|suitesparse|cholmod|draco|zstd|xxhash)' "$file"; then
    report "public header $file includes a dependency's header"
  fi
done

if [ $violations -gt 0 ]; then
  echo "layering: $violations violation(s)"
  exit 1
fi
echo "layering: all includes point the right way"
