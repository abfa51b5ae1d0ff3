#pragma once
// A text file cut into chunks at line ends, so that threads can check and parse the chunks independently:
// each chunk counts its lines, and a line's number is the chunks' counts before it (a prefix sum) plus
// its place in its chunk. No table of lines is built.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string_view>
#include <vector>

#include "spacecurve/common/parallel_tasks.h"

namespace spacecurve::io::detail {

/// The size text files are cut into (at the next line end): large enough that a chunk costs far more
/// than handing it to a thread, small enough for a few hundred chunks in 100 MB.
constexpr std::size_t kTextChunkBytes = std::size_t{1} << 18;

/// One piece of the text: whole lines, the last one of the text possibly without its '\n'.
struct TextChunk {
  std::size_t begin = 0, end = 0;  // byte range in the text
  std::size_t lines = 0;           // lines that start in it
  bool binary = false;             // holds a control byte other than '\t', '\n', '\r'
  std::size_t first_line = 0;      // 1-based number of its first line in the file
};

/// A byte that does not belong in a text file (NUL and the other control characters).
inline bool isBinaryByte(unsigned char c) { return c < 0x20 && c != '\n' && c != '\r' && c != '\t'; }

/// Chunks of about `target` bytes covering `text` from `begin` on (a line start), each ending just after
/// a '\n' (the last one at the end of the text).
inline std::vector<TextChunk> cutIntoChunks(std::string_view text, std::size_t begin, std::size_t target) {
  std::vector<TextChunk> chunks;
  while (begin < text.size()) {
    std::size_t end = text.size();
    if (text.size() - begin > target) {
      const void* nl = std::memchr(text.data() + begin + target, '\n', text.size() - begin - target);
      if (nl) end = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1;
    }
    chunks.push_back({begin, end});
    begin = end;
  }
  return chunks;
}

/// Counts the lines of every chunk and flags binary bytes, chunks in parallel, then numbers each chunk's
/// first line (the first chunk's is `first_line`). Written for the vectoriser: byte counters, no branch
/// per byte (about 6 GB/s on one core).
inline void scanChunks(std::string_view text, std::vector<TextChunk>& chunks, std::size_t first_line) {
  parallelTasks(chunks.size(), 0, [&](std::size_t index) {
    TextChunk& chunk = chunks[index];
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    std::size_t newlines = 0;
    unsigned bad = 0;
    for (std::size_t block = chunk.begin; block < chunk.end; block += 240) {  // byte counters: 240 < 256
      const std::size_t stop = std::min(chunk.end, block + 240);
      unsigned char count = 0, binary = 0;
      for (std::size_t i = block; i < stop; ++i) {
        const unsigned char c = p[i];
        count = static_cast<unsigned char>(count + (c == '\n'));
        binary = static_cast<unsigned char>(binary | ((c < 0x20) & (c != '\n') & (c != '\r') & (c != '\t')));
      }
      newlines += count;
      bad |= binary;
    }
    chunk.binary = bad != 0;
    chunk.lines = newlines + (chunk.end > chunk.begin && text[chunk.end - 1] != '\n' ? 1 : 0);
  });
  for (TextChunk& chunk : chunks) {
    chunk.first_line = first_line;
    first_line += chunk.lines;
  }
}

/// The 1-based line of the first binary byte of `text`, or 0 if there is none.
inline std::size_t firstBinaryLine(std::string_view text) {
  std::size_t line = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') ++line;
    if (isBinaryByte(c)) return line;
  }
  return 0;
}

/// Calls `f(line, number)` for every line of `text[begin, end)` (whole lines), `line` without its '\n' or
/// "\r\n", numbered from `number`; stops early when `f` returns false.
template <class F>
void forEachLine(std::string_view text, std::size_t begin, std::size_t end, std::size_t number, F&& f) {
  const char* p = text.data() + begin;
  const char* const stop = text.data() + end;
  while (p < stop) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(stop - p)));
    const char* line_end = nl ? nl : stop;
    std::string_view line(p, static_cast<std::size_t>(line_end - p));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!f(line, number++)) return;
    p = nl ? nl + 1 : stop;
  }
}

}  // namespace spacecurve::io::detail
