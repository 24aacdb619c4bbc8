// Reads the exported symbols of a shared object from its ELF dynamic symbol
// table (.dynsym, SHT_DYNSYM), without external tools.
#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <rl/host/check.hpp>
#include <stdexcept>

namespace rl::host::check {

namespace {

template <class T>
T read_at(const std::string& file, uint64_t offset, const std::string& path) {
  if (offset > file.size() || file.size() - offset < sizeof(T))
    throw std::runtime_error("'" + path + "' is truncated (ELF structure past the end)");
  T value;
  std::memcpy(&value, file.data() + offset, sizeof(T));
  return value;
}

// Ehdr, Shdr and Sym of one ELF class (32 or 64 bit).
template <class Ehdr, class Shdr, class Sym, unsigned char (*Bind)(unsigned char),
          unsigned char (*Type)(unsigned char)>
std::vector<std::string> dynamic_exports(const std::string& file, const std::string& path) {
  const auto eh = read_at<Ehdr>(file, 0, path);
  if (eh.e_type != ET_DYN) throw std::runtime_error("'" + path + "' is not an ELF shared object");
  if (eh.e_shoff == 0 || eh.e_shentsize != sizeof(Shdr))
    throw std::runtime_error("'" + path + "' has no section headers to find .dynsym in");
  std::vector<std::string> names;
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    const auto sh = read_at<Shdr>(file, eh.e_shoff + uint64_t{i} * sizeof(Shdr), path);
    if (sh.sh_type != SHT_DYNSYM) continue;
    if (sh.sh_link >= eh.e_shnum || sh.sh_entsize != sizeof(Sym))
      throw std::runtime_error("'" + path + "' has a malformed .dynsym");
    const auto strtab = read_at<Shdr>(file, eh.e_shoff + uint64_t{sh.sh_link} * sizeof(Shdr), path);
    const uint64_t n = sh.sh_size / sizeof(Sym);
    for (uint64_t k = 1; k < n; ++k) {  // entry 0 is the null symbol
      const auto sym = read_at<Sym>(file, sh.sh_offset + k * sizeof(Sym), path);
      const unsigned bind = Bind(sym.st_info), type = Type(sym.st_info);
      const unsigned visibility = sym.st_other & 0x3;
      if (sym.st_shndx == SHN_UNDEF) continue;  // imported, not exported
      if (bind != STB_GLOBAL && bind != STB_WEAK && bind != STB_GNU_UNIQUE) continue;
      if (visibility != STV_DEFAULT && visibility != STV_PROTECTED) continue;
      if (type == STT_SECTION || type == STT_FILE) continue;
      if (sym.st_name >= strtab.sh_size)
        throw std::runtime_error("'" + path + "' has a bad symbol name");
      const uint64_t at = strtab.sh_offset + sym.st_name;
      if (at >= file.size()) throw std::runtime_error("'" + path + "' is truncated (.dynstr)");
      names.emplace_back(file.c_str() + at, strnlen(file.c_str() + at, file.size() - at));
    }
  }
  return names;
}

unsigned char bind32(unsigned char info) { return ELF32_ST_BIND(info); }
unsigned char type32(unsigned char info) { return ELF32_ST_TYPE(info); }
unsigned char bind64(unsigned char info) { return ELF64_ST_BIND(info); }
unsigned char type64(unsigned char info) { return ELF64_ST_TYPE(info); }

}  // namespace

std::vector<std::string> exported_symbols(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < EI_NIDENT || std::memcmp(file.data(), ELFMAG, SELFMAG) != 0)
    throw std::runtime_error("'" + path + "' is not an ELF file");
  if (file[EI_DATA] != ELFDATA2LSB)
    throw std::runtime_error("'" + path + "' is big-endian ELF, which this reader does not handle");
  if (file[EI_CLASS] == ELFCLASS64)
    return dynamic_exports<Elf64_Ehdr, Elf64_Shdr, Elf64_Sym, bind64, type64>(file, path);
  if (file[EI_CLASS] == ELFCLASS32)
    return dynamic_exports<Elf32_Ehdr, Elf32_Shdr, Elf32_Sym, bind32, type32>(file, path);
  throw std::runtime_error("'" + path + "' has an unknown ELF class");
}

}  // namespace rl::host::check
