// Writes the three generated Cassie models (host_sim/model/cassie_mjcf.hpp) to OUTDIR:
//   cassie_sim.xml, cassie_full_22dof.xml, cassie_simple_18dof.xml
// and checks that each compiles in MuJoCo (prints nq, nv, total mass).
// Usage: build/host/cassie-mjcf OUTDIR
#include <cstdio>
#include <string>

#include "hal/posix/cli_args.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

int main(int argc, char** argv) {
  if (argc == 2 && cli::is_help(argv[1])) {
    std::printf("usage: cassie-mjcf OUTDIR   (OUTDIR must exist)\n");
    return 0;
  }
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: cassie-mjcf OUTDIR   (OUTDIR must exist)\n");
    return 2;
  }
  const std::string dir = argv[1];
  struct Item {
    const char* file;
    std::string xml;
  } items[] = {{"cassie_sim.xml", host_sim::cassie_simulation_mjcf()},
               {"cassie_full_22dof.xml", host_sim::cassie_full_reduced_mjcf()},
               {"cassie_simple_18dof.xml", host_sim::cassie_simple_reduced_mjcf()}};
  int status = 0;
  for (const Item& it : items) {
    const std::string path = dir + "/" + it.file;
    FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
    const bool written = std::fwrite(it.xml.data(), 1, it.xml.size(), f) == it.xml.size();
    const bool flushed = std::fflush(f) == 0;
    if (std::fclose(f) != 0 || !written || !flushed) {
      std::fprintf(stderr, "cannot write %s (disk full?)\n", path.c_str());
      return 1;
    }
    char error[1000] = "";
    mjModel* m = host_sim::load_mjcf_string(it.xml, error, sizeof error);
    if (m == nullptr) {
      std::fprintf(stderr, "%s: MuJoCo error: %s\n", path.c_str(), error);
      status = 1;
      continue;
    }
    std::printf("%s: nq %d nv %d nu %d neq %d total mass %.6f kg\n", path.c_str(), m->nq, m->nv, m->nu, m->neq,
                mj_getTotalmass(m));
    mj_deleteModel(m);
  }
  return status;
}
