#pragma once
// The video stream fields ffprobe reports for an mp4 (codec_name, pix_fmt, width, height,
// nb_read_frames), for the video tests. Empty if ffprobe could not be run.
#include <array>
#include <cstdio>
#include <map>
#include <string>

namespace crater::test {

inline std::map<std::string, std::string> ffprobe(const std::string& path) {
  const std::string command =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=noprint_wrappers=1 '" + path + "'";
  std::map<std::string, std::string> fields;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return fields;
  std::array<char, 256> line;
  while (std::fgets(line.data(), line.size(), pipe)) {
    std::string l = line.data();
    while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.pop_back();
    const auto eq = l.find('=');
    if (eq != std::string::npos) fields[l.substr(0, eq)] = l.substr(eq + 1);
  }
  pclose(pipe);
  return fields;
}

}  // namespace crater::test
