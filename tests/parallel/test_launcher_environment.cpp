#include <gtest/gtest.h>

#include <map>
#include <string>

#include "parallel/mpi_env.hpp"

using namespace freeflight;

namespace {

// An environment of the given variables only.
bool launched(const std::map<std::string, std::string>& env) {
  return parallel::launcher_environment([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

}  // namespace

TEST(LauncherEnvironment, APlainShellIsNoLaunch) {
  EXPECT_FALSE(launched({}));
  EXPECT_FALSE(launched({{"HOME", "/root"}, {"OMP_NUM_THREADS", "2"}, {"OMPI_MCA_btl", "self"}}));
}

TEST(LauncherEnvironment, EachLaunchersOwnVariable) {
  EXPECT_TRUE(launched({{"OMPI_COMM_WORLD_SIZE", "2"}}));  // OpenMPI's mpirun
  EXPECT_TRUE(launched({{"PMIX_RANK", "0"}}));             // a PMIx server (OpenMPI 5, srun --mpi=pmix)
  EXPECT_TRUE(launched({{"PMI_RANK", "1"}}));              // Hydra (MPICH, Intel MPI), srun --mpi=pmi2
  EXPECT_TRUE(launched({{"PMI_FD", "5"}}));
  EXPECT_TRUE(launched({{"MPI_LOCALNRANKS", "2"}}));
  EXPECT_TRUE(launched({{"MV2_COMM_WORLD_RANK", "0"}}));
  EXPECT_TRUE(launched({{"PALS_RANKID", "0"}}));
  EXPECT_TRUE(launched({{"ALPS_APP_PE", "0"}}));
}

TEST(LauncherEnvironment, SlurmOnlyInANumberedJobStep) {
  // The batch script's shell and salloc's: a job, no step.
  EXPECT_FALSE(launched({{"SLURM_JOB_ID", "1234"}, {"SLURM_NODELIST", "n[1-2]"}, {"SLURM_NTASKS", "4"}}));
  // srun's tasks: step 0, 1, ...
  EXPECT_TRUE(launched({{"SLURM_JOB_ID", "1234"}, {"SLURM_STEP_ID", "0"}, {"SLURM_PROCID", "3"}}));
  EXPECT_TRUE(launched({{"SLURM_STEP_ID", "17"}}));
  // The batch, extern and interactive steps (ids from 0xfffffff0 up, or by name) launch no ranks.
  EXPECT_FALSE(launched({{"SLURM_STEP_ID", "4294967291"}}));
  EXPECT_FALSE(launched({{"SLURM_STEP_ID", "4294967290"}}));
  EXPECT_FALSE(launched({{"SLURM_STEP_ID", "batch"}}));
  EXPECT_FALSE(launched({{"SLURM_STEP_ID", "interactive"}}));
  EXPECT_FALSE(launched({{"SLURM_STEP_ID", ""}}));
}
