#include "runtime/fwbuild/module_loader.h"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace crazysim::rt::fwbuild {
namespace {

constexpr std::uint64_t kPage = 4096;
std::uint64_t page_down(std::uint64_t v) { return v & ~(kPage - 1); }
std::uint64_t page_up(std::uint64_t v) { return (v + kPage - 1) & ~(kPage - 1); }

int prot_of(std::uint32_t flags) {
  return ((flags & PF_R) ? PROT_READ : 0) | ((flags & PF_W) ? PROT_WRITE : 0) |
         ((flags & PF_X) ? PROT_EXEC : 0);
}

}  // namespace

// What every copy of one file shares: the file (kept open: the copies' code is mapped from
// it), its headers, its dynamic symbols by name and its functions by address.
struct LoadedModule::File {
  int fd = -1;
  const std::uint8_t* image = nullptr;  // the whole file, read-only
  std::size_t size = 0;
  std::vector<Elf64_Phdr> loads;
  std::uint64_t span = 0;  // from vaddr 0 to the end of the last segment, page-rounded
  std::uint64_t relro_start = 0, relro_size = 0;
  const Elf64_Sym* dynsym = nullptr;
  const char* dynstr = nullptr;
  const Elf64_Rela* rela = nullptr;
  std::size_t rela_count = 0;
  const Elf64_Rela* jmprel = nullptr;
  std::size_t jmprel_count = 0;
  std::uint64_t init = 0, fini = 0, init_array = 0, fini_array = 0;
  std::size_t init_array_count = 0, fini_array_count = 0;
  std::vector<std::string> needed;
  std::unordered_map<std::string, std::uint64_t> exports;  // defined dynamic symbols
  struct Function {
    std::uint64_t start, size;
    const char* name;
  };
  std::vector<Function> functions;  // by start

  ~File() {
    if (image != nullptr) munmap(const_cast<std::uint8_t*>(image), size);
    if (fd >= 0) close(fd);
  }

  // The file's bytes at virtual address `v` (inside a segment's file part), or nullptr.
  const std::uint8_t* at(std::uint64_t v, std::uint64_t bytes = 1) const {
    for (const auto& p : loads)
      if (v >= p.p_vaddr && v + bytes <= p.p_vaddr + p.p_filesz)
        return image + p.p_offset + (v - p.p_vaddr);
    return nullptr;
  }

  bool parse(std::string* error);
};

bool LoadedModule::File::parse(std::string* error) {
  auto fail = [&](const std::string& why) {
    *error = why;
    return false;
  };
  if (size < sizeof(Elf64_Ehdr)) return fail("not an ELF file");
  const auto* eh = reinterpret_cast<const Elf64_Ehdr*>(image);
  if (std::memcmp(eh->e_ident, ELFMAG, SELFMAG) != 0 || eh->e_ident[EI_CLASS] != ELFCLASS64 ||
      eh->e_type != ET_DYN || eh->e_machine != EM_X86_64)
    return fail("not an x86-64 shared object");
  if (eh->e_phoff + std::uint64_t{eh->e_phnum} * sizeof(Elf64_Phdr) > size)
    return fail("truncated program headers");
  const auto* ph = reinterpret_cast<const Elf64_Phdr*>(image + eh->e_phoff);
  const Elf64_Phdr* dynamic = nullptr;
  for (int i = 0; i < eh->e_phnum; ++i) {
    if (ph[i].p_type == PT_LOAD) {
      if (ph[i].p_offset + ph[i].p_filesz > size) return fail("a segment lies past the file's end");
      if ((ph[i].p_offset % kPage) != (ph[i].p_vaddr % kPage))
        return fail("a segment is not page-congruent");
      loads.push_back(ph[i]);
      span = std::max(span, page_up(ph[i].p_vaddr + ph[i].p_memsz));
    } else if (ph[i].p_type == PT_DYNAMIC) {
      dynamic = &ph[i];
    } else if (ph[i].p_type == PT_TLS) {
      return fail("the module has thread-local storage, which crazysim's loader does not set up");
    } else if (ph[i].p_type == PT_GNU_RELRO) {
      relro_start = ph[i].p_vaddr;
      relro_size = ph[i].p_memsz;
    }
  }
  if (loads.empty() || dynamic == nullptr) return fail("no loadable segment or no dynamic section");
  if (loads.front().p_vaddr != 0) return fail("the first segment does not start at 0");

  std::uint64_t strtab = 0, symtab = 0, rela_at = 0, rela_size = 0, jmprel_at = 0, jmprel_size = 0;
  std::vector<std::uint64_t> needed_at;
  const auto* dyn = reinterpret_cast<const Elf64_Dyn*>(image + dynamic->p_offset);
  const std::size_t ndyn = dynamic->p_filesz / sizeof(Elf64_Dyn);
  for (std::size_t i = 0; i < ndyn && dyn[i].d_tag != DT_NULL; ++i) {
    const std::uint64_t v = dyn[i].d_un.d_val;
    switch (dyn[i].d_tag) {
      case DT_STRTAB:
        strtab = v;
        break;
      case DT_SYMTAB:
        symtab = v;
        break;
      case DT_RELA:
        rela_at = v;
        break;
      case DT_RELASZ:
        rela_size = v;
        break;
      case DT_JMPREL:
        jmprel_at = v;
        break;
      case DT_PLTRELSZ:
        jmprel_size = v;
        break;
      case DT_PLTREL:
        if (v != DT_RELA) return fail("PLT relocations are not RELA");
        break;
      case DT_REL:
        return fail("REL relocations (only RELA is supported)");
      case DT_TEXTREL:
        return fail("relocations in the code segment (build it position-independent)");
      case DT_INIT:
        init = v;
        break;
      case DT_FINI:
        fini = v;
        break;
      case DT_INIT_ARRAY:
        init_array = v;
        break;
      case DT_INIT_ARRAYSZ:
        init_array_count = v / sizeof(std::uint64_t);
        break;
      case DT_FINI_ARRAY:
        fini_array = v;
        break;
      case DT_FINI_ARRAYSZ:
        fini_array_count = v / sizeof(std::uint64_t);
        break;
      case DT_NEEDED:
        needed_at.push_back(v);
        break;
      default:
        break;
    }
  }
  dynstr = reinterpret_cast<const char*>(at(strtab));
  dynsym = reinterpret_cast<const Elf64_Sym*>(at(symtab, sizeof(Elf64_Sym)));
  rela = reinterpret_cast<const Elf64_Rela*>(at(rela_at, rela_size));
  rela_count = rela_size / sizeof(Elf64_Rela);
  jmprel = reinterpret_cast<const Elf64_Rela*>(at(jmprel_at, jmprel_size));
  jmprel_count = jmprel_size / sizeof(Elf64_Rela);
  if (dynstr == nullptr || dynsym == nullptr || (rela_size && rela == nullptr) ||
      (jmprel_size && jmprel == nullptr))
    return fail("the dynamic section points outside the file");
  for (std::uint64_t n : needed_at) needed.emplace_back(dynstr + n);

  // Symbol tables from the section headers: .dynsym's count (the exports) and .symtab's
  // functions (the names a fault is described with).
  if (eh->e_shoff != 0 && eh->e_shentsize == sizeof(Elf64_Shdr) &&
      eh->e_shoff + std::uint64_t{eh->e_shnum} * sizeof(Elf64_Shdr) <= size) {
    const auto* sh = reinterpret_cast<const Elf64_Shdr*>(image + eh->e_shoff);
    for (int i = 0; i < eh->e_shnum; ++i) {
      if (sh[i].sh_type != SHT_DYNSYM && sh[i].sh_type != SHT_SYMTAB) continue;
      if (sh[i].sh_offset + sh[i].sh_size > size || sh[i].sh_link >= eh->e_shnum) continue;
      const auto* syms = reinterpret_cast<const Elf64_Sym*>(image + sh[i].sh_offset);
      const Elf64_Shdr& names = sh[sh[i].sh_link];
      if (names.sh_offset + names.sh_size > size) continue;
      const char* str = reinterpret_cast<const char*>(image + names.sh_offset);
      const std::size_t n = sh[i].sh_size / sizeof(Elf64_Sym);
      for (std::size_t k = 1; k < n; ++k) {
        const Elf64_Sym& s = syms[k];
        if (s.st_name >= names.sh_size || s.st_shndx == SHN_UNDEF) continue;
        if (sh[i].sh_type == SHT_DYNSYM)
          exports.emplace(str + s.st_name, s.st_value);
        else if (ELF64_ST_TYPE(s.st_info) == STT_FUNC)
          functions.push_back({s.st_value, s.st_size, str + s.st_name});
      }
    }
  }
  if (exports.empty()) return fail("the module has no section headers naming its symbols");
  std::sort(functions.begin(), functions.end(),
            [](const Function& a, const Function& b) { return a.start < b.start; });
  return true;
}

std::unique_ptr<LoadedModule> LoadedModule::load(const std::string& path, std::string* error) {
  std::shared_ptr<const File> file = open_file(path, error);
  if (!file) return nullptr;
  std::unique_ptr<LoadedModule> m(new LoadedModule);
  m->file_ = file;
  m->span_ = file->span;
  // Below 2 GiB, all of it reserved at once, then each segment mapped over its place.
  void* at = mmap(nullptr, m->span_, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_32BIT, -1, 0);
  if (at == MAP_FAILED) {
    *error = std::string("cannot reserve the module's address space below 2 GiB: ") +
             std::strerror(errno);
    return nullptr;
  }
  m->base_ = static_cast<std::uint8_t*>(at);
  for (const auto& p : file->loads) {
    const std::uint64_t start = page_down(p.p_vaddr);
    const std::uint64_t file_end = p.p_vaddr + p.p_filesz;
    const std::uint64_t mem_end = page_up(p.p_vaddr + p.p_memsz);
    const bool writable = (p.p_flags & PF_W) != 0;
    const int prot = prot_of(p.p_flags);
    // The file's part: shared pages for code and read-only data (never written, so the
    // copies keep sharing them); private copy-on-write pages for the writable segment.
    if (p.p_filesz > 0) {
      const std::uint64_t len = page_up(file_end) - start;
      if (mmap(m->base_ + start, len, prot, MAP_PRIVATE | MAP_FIXED, file->fd,
               static_cast<off_t>(page_down(p.p_offset))) == MAP_FAILED) {
        *error = std::string("cannot map a segment of the module: ") + std::strerror(errno);
        return nullptr;
      }
      // The last file page's tail belongs to .bss: zero it.
      if (writable && page_up(file_end) > file_end)
        std::memset(m->base_ + file_end, 0, page_up(file_end) - file_end);
    }
    const std::uint64_t anon_start = p.p_filesz > 0 ? page_up(file_end) : start;
    if (mem_end > anon_start &&
        mmap(m->base_ + anon_start, mem_end - anon_start, prot,
             MAP_PRIVATE | MAP_FIXED | MAP_ANONYMOUS, -1, 0) == MAP_FAILED) {
      *error = std::string("cannot map the module's .bss: ") + std::strerror(errno);
      return nullptr;
    }
  }

  // The process's libraries the module needs (libc, libm: loaded already; dlopen only
  // takes a reference), searched for its undefined symbols before the global scope.
  std::vector<void*> libraries;
  for (const auto& lib : file->needed)
    if (void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_NOLOAD)) libraries.push_back(h);
  auto resolve = [&](std::uint32_t index, std::uint64_t* value) {
    const Elf64_Sym& s = file->dynsym[index];
    if (s.st_shndx != SHN_UNDEF) {  // -Bsymbolic: the module's own definition
      *value = reinterpret_cast<std::uint64_t>(m->base_ + s.st_value);
      return true;
    }
    const char* name = file->dynstr + s.st_name;
    void* found = nullptr;
    for (void* h : libraries)
      if ((found = dlsym(h, name)) != nullptr) break;
    if (found == nullptr) found = dlsym(RTLD_DEFAULT, name);
    if (found == nullptr && ELF64_ST_BIND(s.st_info) != STB_WEAK) {
      *error = std::string("undefined symbol: ") + name;
      return false;
    }
    *value = reinterpret_cast<std::uint64_t>(found);
    return true;
  };
  auto apply = [&](const Elf64_Rela* table, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      const Elf64_Rela& r = table[i];
      if (r.r_offset + 8 > m->span_) {
        *error = "a relocation lies outside the module";
        return false;
      }
      auto* where = reinterpret_cast<std::uint64_t*>(m->base_ + r.r_offset);
      const std::uint32_t type = ELF64_R_TYPE(r.r_info);
      std::uint64_t s = 0;
      switch (type) {
        case R_X86_64_NONE:
          break;
        case R_X86_64_RELATIVE:
          *where = reinterpret_cast<std::uint64_t>(m->base_) + r.r_addend;
          break;
        case R_X86_64_64:
          if (!resolve(ELF64_R_SYM(r.r_info), &s)) return false;
          *where = s + r.r_addend;
          break;
        case R_X86_64_GLOB_DAT:
        case R_X86_64_JUMP_SLOT:
          if (!resolve(ELF64_R_SYM(r.r_info), &s)) return false;
          *where = s;
          break;
        default:
          *error = "unsupported relocation type " + std::to_string(type) +
                   " (crazysim's loader takes RELATIVE, 64, GLOB_DAT and JUMP_SLOT)";
          return false;
      }
    }
    return true;
  };
  const bool relocated =
      apply(file->rela, file->rela_count) && apply(file->jmprel, file->jmprel_count);
  for (void* h : libraries) dlclose(h);
  if (!relocated) return nullptr;
  if (file->relro_size > 0)
    mprotect(m->base_ + page_down(file->relro_start),
             page_down(file->relro_start + file->relro_size) - page_down(file->relro_start),
             PROT_READ);

  using Init = void (*)();
  if (file->init != 0) reinterpret_cast<Init>(m->base_ + file->init)();
  for (std::size_t i = 0; i < file->init_array_count; ++i) {
    const auto f = reinterpret_cast<const std::uint64_t*>(m->base_ + file->init_array)[i];
    if (f != 0 && f != ~std::uint64_t{0}) reinterpret_cast<Init>(f)();
  }
  m->initialised_ = true;
  return m;
}

LoadedModule::~LoadedModule() {
  if (initialised_) {
    using Fini = void (*)();
    for (std::size_t i = file_->fini_array_count; i-- > 0;) {
      const auto f = reinterpret_cast<const std::uint64_t*>(base_ + file_->fini_array)[i];
      if (f != 0 && f != ~std::uint64_t{0}) reinterpret_cast<Fini>(f)();
    }
    if (file_->fini != 0) reinterpret_cast<Fini>(base_ + file_->fini)();
  }
  if (base_ != nullptr) munmap(base_, span_);
}

void* LoadedModule::symbol(const char* name) const {
  const auto it = file_->exports.find(name);
  return it == file_->exports.end() ? nullptr : base_ + it->second;
}

bool LoadedModule::contains(const void* address) const {
  const auto* a = static_cast<const std::uint8_t*>(address);
  return a >= base_ && a < base_ + span_;
}

std::string LoadedModule::describe(const void* address) const {
  if (!contains(address)) return {};
  const std::uint64_t v = static_cast<const std::uint8_t*>(address) - base_;
  const auto& fs = file_->functions;
  auto it = std::upper_bound(fs.begin(), fs.end(), v,
                             [](std::uint64_t x, const File::Function& f) { return x < f.start; });
  if (it == fs.begin()) return {};
  --it;
  if (v >= it->start + std::max<std::uint64_t>(it->size, 1)) return {};
  char offset[32];
  std::snprintf(offset, sizeof offset, "+0x%lx", static_cast<unsigned long>(v - it->start));
  return it->name + std::string(offset);
}

// One parsed file per path and version, shared by its copies while any is loaded.
std::shared_ptr<const LoadedModule::File> LoadedModule::open_file(const std::string& path,
                                                                  std::string* error) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const LoadedModule::File>> files;
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  // A rebuilt file is another version (a new inode or time), parsed and mapped anew.
  const std::string key = path + "|" + std::to_string(st.st_ino) + "|" +
                          std::to_string(st.st_mtim.tv_sec) + "." +
                          std::to_string(st.st_mtim.tv_nsec) + "|" + std::to_string(st.st_size);
  std::lock_guard<std::mutex> lock(mutex);
  if (auto shared = files[key].lock()) return shared;
  auto file = std::make_shared<LoadedModule::File>();
  file->fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (file->fd < 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  file->size = static_cast<std::size_t>(st.st_size);
  void* image = mmap(nullptr, file->size, PROT_READ, MAP_PRIVATE, file->fd, 0);
  if (image == MAP_FAILED) {
    *error = "cannot map " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  file->image = static_cast<const std::uint8_t*>(image);
  std::string why;
  if (!file->parse(&why)) {
    *error = path + ": " + why;
    return nullptr;
  }
  files[key] = file;
  return file;
}

}  // namespace crazysim::rt::fwbuild
