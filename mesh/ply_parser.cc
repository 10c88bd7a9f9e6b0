// SPDX-License-Identifier: Apache-2.0
// PLY (Turk 1994; the format as documented with the original ply library): an ASCII header
// declaring elements and their properties, then the data in ASCII or in binary of either byte
// order. We take x, y, z of the "vertex" element and the "vertex_indices" (or "vertex_index")
// list of the "face" element; for frame 0 (info->read_attributes) also the vertex texture
// coordinates ("u v", "s t" or "texture_u texture_v") and colours ("red green blue [alpha]",
// uchar / 255 or float and double as they are, in [0, 1]) and the face list "texcoord" (2 floats
// per corner, as MeshLab writes it). Every other element and property is skipped.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_parsers.h"
#include "mesh/text_scan.h"

namespace ddc::mesh {
namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ParseType(std::string_view name, PlyType* type) {
  struct Entry {
    const char* name;
    PlyType type;
  };
  static constexpr Entry kTypes[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const Entry& e : kTypes) {
    if (name == e.name) {
      *type = e.type;
      return true;
    }
  }
  return false;
}

size_t TypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

bool IsIntegerType(PlyType type) { return type != PlyType::kFloat32 && type != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // of the value, or of the list items
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class Encoding { kAscii, kBinaryLittle, kBinaryBig };

// What the parse of one file needs to know about its header.
struct PlyHeader {
  Encoding encoding = Encoding::kAscii;
  std::vector<PlyElement> elements;
  size_t data_offset = 0;  // first byte after "end_header\n"
  uint32_t data_line = 0;  // line number of the first data line (ASCII)
};

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !IsBlank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

class PlyParser {
 public:
  PlyParser(const char* data, size_t size, const std::string& name, std::vector<float>* positions,
            FaceSink* faces, ParsedAttributes* attributes)
      : data_(data),
        end_(data + size),
        name_(name),
        positions_(positions),
        faces_(faces),
        attributes_(attributes) {}

  Status Parse(ParsedFileInfo* info) {
    Status status = ParseHeader();
    if (!status.ok()) return status;
    switch (header_.encoding) {
      case Encoding::kAscii:
        info->format = MeshFormat::kPlyAscii;
        break;
      case Encoding::kBinaryLittle:
        info->format = MeshFormat::kPlyBinaryLittleEndian;
        break;
      case Encoding::kBinaryBig:
        info->format = MeshFormat::kPlyBinaryBigEndian;
        break;
    }
    status = header_.encoding == Encoding::kAscii ? ParseAsciiBody() : ParseBinaryBody();
    if (!status.ok() || attributes_ == nullptr) return status;
    // Per-corner texture coordinates, when the faces have them, win over per-vertex ones.
    if (attributes_->corner_texcoords.empty() && !vertex_texcoords_.empty()) {
      attributes_->texcoords = std::move(vertex_texcoords_);
      attributes_->per_vertex_texcoords = true;
    }
    return OkStatus();
  }

 private:
  Status LineError(uint32_t line, const std::string& what) const {
    return mesh::LineError(name_, line, what);
  }
  Status ByteError(const char* at, const std::string& what) const {
    return Status(StatusCode::kInvalidArgument,
                  name_ + ": " + what + " at byte " + std::to_string(at - data_));
  }

  // ---- header ----------------------------------------------------------------------------
  Status ParseHeader() {
    const char* p = data_;
    uint32_t line = 0;
    bool have_format = false;
    for (;;) {
      if (p >= end_) {
        return line == 0 ? LineError(1, "empty file, not a PLY file")
                         : LineError(line, "header ends without 'end_header'");
      }
      ++line;
      const char* eol = p;
      while (eol < end_ && *eol != '\n') ++eol;
      std::string_view text(p, static_cast<size_t>(eol - p));
      if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
      p = eol < end_ ? eol + 1 : end_;
      if (line == 1) {
        if (text != "ply") return LineError(line, "not a PLY file (first line must be 'ply')");
        continue;
      }
      const std::vector<std::string_view> words = SplitWords(text);
      if (words.empty()) continue;
      const std::string_view key = words[0];
      if (key == "comment" || key == "obj_info") continue;
      if (key == "end_header") {
        if (!have_format) return LineError(line, "no 'format' line before 'end_header'");
        header_.data_offset = static_cast<size_t>(p - data_);
        header_.data_line = line + 1;
        return OkStatus();
      }
      if (key == "format") {
        if (words.size() != 3) return LineError(line, "malformed 'format' line");
        if (words[1] == "ascii") {
          header_.encoding = Encoding::kAscii;
        } else if (words[1] == "binary_little_endian") {
          header_.encoding = Encoding::kBinaryLittle;
        } else if (words[1] == "binary_big_endian") {
          header_.encoding = Encoding::kBinaryBig;
        } else {
          return LineError(line, "unknown PLY format '" + std::string(words[1]) + "'");
        }
        if (words[2] != "1.0") {
          return LineError(line, "unsupported PLY version '" + std::string(words[2]) + "'");
        }
        have_format = true;
        continue;
      }
      if (key == "element") {
        if (words.size() != 3) return LineError(line, "malformed 'element' line");
        PlyElement element;
        element.name = std::string(words[1]);
        const char* count_text = words[2].data();
        int64_t count = 0;
        if (!ParseInteger(count_text, words[2].data() + words[2].size(), &count) ||
            count_text != words[2].data() + words[2].size() || count < 0 || count > UINT32_MAX) {
          return LineError(line, "bad element count '" + std::string(words[2]) + "'");
        }
        element.count = static_cast<uint64_t>(count);
        header_.elements.push_back(std::move(element));
        continue;
      }
      if (key == "property") {
        if (header_.elements.empty()) return LineError(line, "'property' before any 'element'");
        PlyProperty property;
        if (words.size() == 5 && words[1] == "list") {
          property.is_list = true;
          if (!ParseType(words[2], &property.count_type) || !IsIntegerType(property.count_type) ||
              !ParseType(words[3], &property.type)) {
            return LineError(line, "bad list property types");
          }
          property.name = std::string(words[4]);
        } else if (words.size() == 3) {
          if (!ParseType(words[1], &property.type)) {
            return LineError(line, "unknown property type '" + std::string(words[1]) + "'");
          }
          property.name = std::string(words[2]);
        } else {
          return LineError(line, "malformed 'property' line");
        }
        header_.elements.back().properties.push_back(std::move(property));
        continue;
      }
      return LineError(line, "unknown header keyword '" + std::string(key) + "'");
    }
  }

  // Where an item's scalar goes: x y z, u v, red green blue alpha.
  enum Slot { kX, kY, kZ, kU, kV, kRed, kGreen, kBlue, kAlpha, kNumSlots };

  // Roles of the properties of the elements we read.
  struct Roles {
    int x = -1, y = -1, z = -1;  // vertex element
    int indices = -1;            // face element
    int texcoords = -1;          // face element, attributes only
    std::vector<int> slots;      // per property: its Slot, or -1 (skipped)
    bool has_uv = false;
    uint32_t color_channels = 0;                         // 0, 3 or 4
    bool color_bytes[4] = {false, false, false, false};  // uchar 0..255, else float 0..1
  };

  // The attribute roles of the vertex element's properties (frame 0 only).
  void FindVertexAttributeRoles(const PlyElement& element, Roles* roles) const {
    auto find = [&](const char* name) {
      for (size_t i = 0; i < element.properties.size(); ++i) {
        if (!element.properties[i].is_list && element.properties[i].name == name) {
          return static_cast<int>(i);
        }
      }
      return -1;
    };
    static constexpr const char* kUvNames[][2] = {
        {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}};
    for (const auto& names : kUvNames) {
      const int u = find(names[0]);
      const int v = find(names[1]);
      if (u >= 0 && v >= 0) {
        roles->slots[u] = kU;
        roles->slots[v] = kV;
        roles->has_uv = true;
        break;
      }
    }
    // Colours of type uchar (0..255), float or double (0..1); other types are skipped.
    static constexpr const char* kColorNames[4] = {"red", "green", "blue", "alpha"};
    int color[4];
    for (int k = 0; k < 4; ++k) {
      color[k] = find(kColorNames[k]);
      if (color[k] < 0) continue;
      const PlyType type = element.properties[color[k]].type;
      if (type == PlyType::kUint8) {
        roles->color_bytes[k] = true;
      } else if (type != PlyType::kFloat32 && type != PlyType::kFloat64) {
        color[k] = -1;
      }
    }
    if (color[0] < 0 || color[1] < 0 || color[2] < 0) return;
    roles->color_channels = color[3] >= 0 ? 4 : 3;
    for (uint32_t k = 0; k < roles->color_channels; ++k) roles->slots[color[k]] = kRed + k;
  }

  Status FindRoles(const PlyElement& element, bool* is_vertex, bool* is_face, Roles* roles) {
    *is_vertex = element.name == "vertex";
    *is_face = element.name == "face";
    roles->slots.assign(element.properties.size(), -1);
    if (*is_vertex && attributes_ != nullptr) FindVertexAttributeRoles(element, roles);
    for (size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& prop = element.properties[i];
      const int index = static_cast<int>(i);
      if (*is_vertex && !prop.is_list) {
        if (prop.name == "x") roles->x = index;
        if (prop.name == "y") roles->y = index;
        if (prop.name == "z") roles->z = index;
      }
      if (*is_face && prop.is_list && prop.name == "texcoord" && attributes_ != nullptr) {
        roles->texcoords = index;
      }
      if (*is_face && prop.is_list &&
          (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
        if (!IsIntegerType(prop.type)) {
          return Status(StatusCode::kInvalidArgument,
                        name_ + ": face list '" + prop.name + "' has a non-integer type");
        }
        roles->indices = index;
      }
    }
    if (*is_vertex) {
      if (seen_vertex_) {
        return Status(StatusCode::kInvalidArgument, name_ + ": more than one 'vertex' element");
      }
      seen_vertex_ = true;
      if (roles->x < 0 || roles->y < 0 || roles->z < 0) {
        return Status(StatusCode::kInvalidArgument,
                      name_ + ": 'vertex' element lacks property x, y or z");
      }
      roles->slots[roles->x] = kX;
      roles->slots[roles->y] = kY;
      roles->slots[roles->z] = kZ;
      if (attributes_ != nullptr) attributes_->color_channels = roles->color_channels;
    }
    if (*is_face) {
      if (seen_face_) {
        return Status(StatusCode::kInvalidArgument, name_ + ": more than one 'face' element");
      }
      seen_face_ = true;
      if (roles->indices < 0) {
        return Status(StatusCode::kInvalidArgument,
                      name_ + ": 'face' element lacks a 'vertex_indices' list");
      }
    }
    return OkStatus();
  }

  // An error in an item: at its line (ASCII) or byte (binary, line 0).
  Status ItemError(uint32_t line, const char* at, const std::string& what) const {
    return line != 0 ? LineError(line, what) : ByteError(at, what);
  }

  // The face item just read: its polygon and, with a texcoord list, one pair per corner.
  Status FinishFace(const Roles& roles, uint32_t line, const char* at) {
    if (polygon_.size() < 3) {
      return ItemError(
          line, at,
          "face has " + std::to_string(polygon_.size()) + " vertices, at least 3 are needed");
    }
    if (!faces_->Add(polygon_.data(), static_cast<uint32_t>(polygon_.size()), line)) {
      return ItemError(line, at, faces_->Mismatch());
    }
    if (roles.texcoords < 0) return OkStatus();
    if (face_texcoords_.size() != 2 * polygon_.size()) {
      return ItemError(line, at,
                       "face " + std::to_string(faces_->count() - 1) + " has " +
                           std::to_string(face_texcoords_.size()) + " texcoord values for " +
                           std::to_string(polygon_.size()) + " corners (2 per corner)");
    }
    for (size_t c = 0; c < polygon_.size(); ++c) {
      attributes_->corner_texcoords.push_back(
          static_cast<uint32_t>(attributes_->texcoords.size() / 2));
      attributes_->texcoords.push_back(face_texcoords_[2 * c]);
      attributes_->texcoords.push_back(face_texcoords_[2 * c + 1]);
    }
    return OkStatus();
  }

  // The vertex item just read (values_ by Slot): its position, texture coordinate, colour.
  Status FinishVertex(const Roles& roles, uint32_t line, const char* at) {
    positions_->insert(positions_->end(), values_, values_ + 3);
    if (roles.has_uv)
      vertex_texcoords_.insert(vertex_texcoords_.end(), values_ + kU, values_ + kV + 1);
    for (uint32_t k = 0; k < roles.color_channels; ++k) {
      const float read = values_[kRed + k];
      float value = read;
      if (roles.color_bytes[k]) {  // ASCII text may hold any number: outside 0..255 is refused
        value = read >= 0.0f && read <= 255.0f ? ColorFromByte(static_cast<uint32_t>(read)) : -1.0f;
      }
      if (!(value >= 0.0f && value <= 1.0f)) {
        static constexpr const char* kNames[4] = {"red", "green", "blue", "alpha"};
        return ItemError(line, at,
                         "vertex " + std::to_string(positions_->size() / 3 - 1) + ": colour '" +
                             kNames[k] + "' is outside [0, 1]");
      }
      attributes_->colors.push_back(value);
    }
    return OkStatus();
  }

  // ---- ASCII body: whitespace-separated tokens, one element item per line by convention ---
  Status ParseAsciiBody() {
    const char* p = data_ + header_.data_offset;
    uint32_t line = header_.data_line;
    // Moves to the next token, counting lines; false at the end of the data.
    auto next_token = [&]() {
      for (;;) {
        p = SkipBlanks(p, end_);
        if (p >= end_) return false;
        if (*p == '\n') {
          ++p;
          ++line;
        } else if (*p == '\r') {
          ++p;
          if (p < end_ && *p == '\n') ++p;
          ++line;
        } else {
          return true;
        }
      }
    };
    auto token_end = [&]() {
      const char* q = p;
      while (q < end_ && !IsBlank(*q) && !IsLineEnd(*q)) ++q;
      return q;
    };
    auto read_integer = [&](int64_t* value, const char* what) -> Status {
      if (!next_token())
        return LineError(line, std::string("unexpected end of file, expected ") + what);
      const char* token = p;
      if (!ParseInteger(p, end_, value) || (p < end_ && !IsBlank(*p) && !IsLineEnd(*p))) {
        return LineError(
            line, std::string("expected ") + what + ", found " + TokenForMessage(token, end_));
      }
      return OkStatus();
    };

    for (const PlyElement& element : header_.elements) {
      bool is_vertex = false;
      bool is_face = false;
      Roles roles;
      Status status = FindRoles(element, &is_vertex, &is_face, &roles);
      if (!status.ok()) return status;
      if (element.properties.empty()) continue;  // items without properties take no bytes
      // Each item takes at least one byte per property: bounds what we reserve.
      const size_t remaining = static_cast<size_t>(end_ - p);
      if (element.count > remaining) {
        return LineError(line, "element '" + element.name + "' declares " +
                                   std::to_string(element.count) + " items, more than the " +
                                   std::to_string(remaining) + " bytes left");
      }
      if (is_vertex) positions_->reserve(static_cast<size_t>(element.count) * 3);
      for (uint64_t item = 0; item < element.count; ++item) {
        std::fill(values_, values_ + kNumSlots, 0.0f);
        polygon_.clear();
        face_texcoords_.clear();
        for (size_t k = 0; k < element.properties.size(); ++k) {
          const PlyProperty& prop = element.properties[k];
          const int role = static_cast<int>(k);
          if (prop.is_list) {
            int64_t n = 0;
            Status s = read_integer(&n, "a list length");
            if (!s.ok()) return s;
            if (n < 0) return LineError(line, "negative list length");
            const bool indices = is_face && role == roles.indices;
            const bool texcoords = is_face && role == roles.texcoords;
            for (int64_t i = 0; i < n; ++i) {
              if (texcoords) {
                if (!next_token()) return LineError(line, "unexpected end of file in a list");
                const char* token = p;
                float value = 0.0f;
                const NumberError error = ParseFloat(p, end_, &value);
                if (error != NumberError::kOk) {
                  return LineError(line, std::string("texcoord: ") + NumberErrorText(error) +
                                             ", found " + TokenForMessage(token, end_));
                }
                face_texcoords_.push_back(value);
              } else if (indices) {
                int64_t index = 0;
                s = read_integer(&index, "a vertex index");
                if (!s.ok()) return s;
                if (index < 0 || index > UINT32_MAX - 1) {
                  return LineError(line, "vertex index " + std::to_string(index) + " out of range");
                }
                polygon_.push_back(static_cast<uint32_t>(index));
              } else {
                if (!next_token()) return LineError(line, "unexpected end of file in a list");
                p = token_end();
              }
            }
            continue;
          }
          if (!next_token()) {
            return LineError(line, "unexpected end of file in element '" + element.name + "'");
          }
          if (roles.slots[role] >= 0) {
            const char* token = p;
            float value = 0.0f;
            const NumberError error = ParseFloat(p, end_, &value);
            if (error != NumberError::kOk) {
              return LineError(line, std::string(NumberErrorText(error)) + ", found " +
                                         TokenForMessage(token, end_));
            }
            values_[roles.slots[role]] = value;
          } else {
            p = token_end();
          }
        }
        Status s = is_vertex ? FinishVertex(roles, line, p)
                             : (is_face ? FinishFace(roles, line, p) : OkStatus());
        if (!s.ok()) return s;
      }
    }
    return OkStatus();
  }

  // ---- binary body ----------------------------------------------------------------------
  template <typename T>
  T Load(const char* at) const {
    T value;
    if (header_.encoding == Encoding::kBinaryLittle) {
      std::memcpy(&value, at, sizeof(T));
      if (!kHostLittleEndian) value = ByteSwap(value);
    } else {
      std::memcpy(&value, at, sizeof(T));
      if (kHostLittleEndian) value = ByteSwap(value);
    }
    return value;
  }

  template <typename T>
  static T ByteSwap(T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T) / 2; ++i) {
      const unsigned char t = bytes[i];
      bytes[i] = bytes[sizeof(T) - 1 - i];
      bytes[sizeof(T) - 1 - i] = t;
    }
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  // Reads one scalar at at (bounds checked by the caller) as double / as integer.
  double LoadAsDouble(PlyType type, const char* at) const {
    switch (type) {
      case PlyType::kInt8:
        return static_cast<int8_t>(*at);
      case PlyType::kUint8:
        return static_cast<uint8_t>(*at);
      case PlyType::kInt16:
        return Load<int16_t>(at);
      case PlyType::kUint16:
        return Load<uint16_t>(at);
      case PlyType::kInt32:
        return Load<int32_t>(at);
      case PlyType::kUint32:
        return Load<uint32_t>(at);
      case PlyType::kFloat32:
        return Load<float>(at);
      case PlyType::kFloat64:
        return Load<double>(at);
    }
    return 0;
  }
  int64_t LoadAsInteger(PlyType type, const char* at) const {
    switch (type) {
      case PlyType::kInt8:
        return static_cast<int8_t>(*at);
      case PlyType::kUint8:
        return static_cast<uint8_t>(*at);
      case PlyType::kInt16:
        return Load<int16_t>(at);
      case PlyType::kUint16:
        return Load<uint16_t>(at);
      case PlyType::kInt32:
        return Load<int32_t>(at);
      case PlyType::kUint32:
        return Load<uint32_t>(at);
      default:
        return -1;  // not reached: list counts and indices are integer types
    }
  }
  // A coordinate as float32: float32 exactly, others rounded once to nearest.
  float LoadCoordinate(PlyType type, const char* at) const {
    if (type == PlyType::kFloat32) return Load<float>(at);
    return static_cast<float>(LoadAsDouble(type, at));
  }

  Status ParseBinaryBody() {
    const char* p = data_ + header_.data_offset;
    for (const PlyElement& element : header_.elements) {
      bool is_vertex = false;
      bool is_face = false;
      Roles roles;
      Status status = FindRoles(element, &is_vertex, &is_face, &roles);
      if (!status.ok()) return status;
      if (element.properties.empty()) continue;  // items without properties take no bytes
      // Smallest possible item (lists empty): the declared count must fit in what is left.
      size_t min_item = 0;
      for (const PlyProperty& prop : element.properties) {
        min_item += TypeSize(prop.is_list ? prop.count_type : prop.type);
      }
      const size_t remaining = static_cast<size_t>(end_ - p);
      if (min_item > 0 && element.count > remaining / min_item) {
        return ByteError(p, "element '" + element.name + "' declares " +
                                std::to_string(element.count) + " items of at least " +
                                std::to_string(min_item) + " bytes, but only " +
                                std::to_string(remaining) + " bytes follow");
      }
      if (is_vertex) positions_->reserve(static_cast<size_t>(element.count) * 3);
      for (uint64_t item = 0; item < element.count; ++item) {
        std::fill(values_, values_ + kNumSlots, 0.0f);
        polygon_.clear();
        face_texcoords_.clear();
        const char* item_start = p;
        for (size_t k = 0; k < element.properties.size(); ++k) {
          const PlyProperty& prop = element.properties[k];
          const int role = static_cast<int>(k);
          if (prop.is_list) {
            const size_t count_size = TypeSize(prop.count_type);
            if (static_cast<size_t>(end_ - p) < count_size) {
              return ByteError(p, "unexpected end of data in element '" + element.name + "'");
            }
            const int64_t n = LoadAsInteger(prop.count_type, p);
            p += count_size;
            if (n < 0) return ByteError(p, "negative list length");
            const size_t value_size = TypeSize(prop.type);
            if (static_cast<uint64_t>(n) > static_cast<size_t>(end_ - p) / value_size) {
              return ByteError(
                  p, "unexpected end of data in a list of element '" + element.name + "'");
            }
            if (is_face && role == roles.indices) {
              for (int64_t i = 0; i < n; ++i, p += value_size) {
                const int64_t index = LoadAsInteger(prop.type, p);
                if (index < 0 || index > UINT32_MAX - 1) {
                  return ByteError(p, "vertex index " + std::to_string(index) + " out of range");
                }
                polygon_.push_back(static_cast<uint32_t>(index));
              }
            } else if (is_face && role == roles.texcoords) {
              for (int64_t i = 0; i < n; ++i, p += value_size) {
                const float value = LoadCoordinate(prop.type, p);
                if (!std::isfinite(value)) return ByteError(p, "texcoord value is not finite");
                face_texcoords_.push_back(value);
              }
            } else {
              p += static_cast<size_t>(n) * value_size;
            }
            continue;
          }
          const size_t value_size = TypeSize(prop.type);
          if (static_cast<size_t>(end_ - p) < value_size) {
            return ByteError(p, "unexpected end of data in element '" + element.name + "'");
          }
          if (roles.slots[role] >= 0) {
            const float value = LoadCoordinate(prop.type, p);
            if (std::isnan(value)) return ByteError(p, "coordinate is NaN");
            if (std::isinf(value)) {
              return ByteError(p, prop.type == PlyType::kFloat64 ? "coordinate out of float32 range"
                                                                 : "coordinate is infinite");
            }
            values_[roles.slots[role]] = value;
          }
          p += value_size;
        }
        Status s = is_vertex ? FinishVertex(roles, 0, item_start)
                             : (is_face ? FinishFace(roles, 0, item_start) : OkStatus());
        if (!s.ok()) return s;
      }
    }
    return OkStatus();
  }

  static constexpr bool kHostLittleEndian =
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
      false;
#else
      true;
#endif

  const char* const data_;
  const char* const end_;
  const std::string& name_;
  std::vector<float>* positions_;
  FaceSink* faces_;
  ParsedAttributes* attributes_;  // null: attributes are not read (frames after the first)
  PlyHeader header_;
  bool seen_vertex_ = false;
  bool seen_face_ = false;
  std::vector<uint32_t> polygon_;
  float values_[kNumSlots] = {};       // the current vertex's scalars, by Slot
  std::vector<float> face_texcoords_;  // the current face's texcoord list
  std::vector<float> vertex_texcoords_;
};

}  // namespace

Status ParsePly(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info) {
  positions->clear();
  info->attributes = ParsedAttributes();
  PlyParser parser(data, size, name, positions, faces,
                   info->read_attributes ? &info->attributes : nullptr);
  return parser.Parse(info);
}

}  // namespace ddc::mesh
