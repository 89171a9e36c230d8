/* study_mpi.c: the processes of a study (see bike_study.h), the only file
 * that uses MPI.
 *
 * Compiled twice: into libbike.a without BIKE_MPI (one process; what
 * `bikedesign` runs), and with BIKE_MPI and OpenMPI's flags for
 * bikedesign-mpi.  Even there MPI_Init runs only when a launcher started
 * the process, so that every other command, and a study run without
 * mpirun, starts as fast as the plain build.  Only the main thread calls
 * MPI (the workers have joined before every collective): MPI_THREAD_FUNNELED.
 */
#include "bike_study.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#ifdef BIKE_MPI
#include <mpi.h>
#endif

int bike_study_mpi_launched(void)
{
    /* OpenMPI's mpirun, PMIx launchers (Slurm's srun, prrte), and the
     * PMI of MPICH's hydra. */
    return (getenv("OMPI_COMM_WORLD_SIZE") != NULL) ||
           (getenv("PMIX_RANK") != NULL) || (getenv("PMI_RANK") != NULL);
}

int bike_study_mpi_built(void)
{
#ifdef BIKE_MPI
    return 1;
#else
    return 0;
#endif
}

int bike_study_mpi_env_rank(void)
{
    static const char *const VARS[] = {"OMPI_COMM_WORLD_RANK", "PMIX_RANK",
                                       "PMI_RANK"};
    size_t i;

    for (i = 0; i < sizeof(VARS) / sizeof(VARS[0]); i++) {
        const char *s = getenv(VARS[i]);
        if (s != NULL) {
            char *end;
            long r = strtol(s, &end, 10);
            return ((*end == '\0') && (r >= 0) && (r <= INT_MAX)) ? (int)r
                                                                  : 0;
        }
    }
    return 0;
}

int bike_study_comm_open(bike_study_comm *c, bike_err *err)
{
    c->rank = 0;
    c->size = 1;
    c->mpi = 0;
#ifdef BIKE_MPI
    if (bike_study_mpi_launched()) {
        int provided = 0;
        if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) !=
            MPI_SUCCESS) {
            return bike_err_set(err, BIKE_EFAIL, "MPI_Init failed");
        }
        c->mpi = 1;
        MPI_Comm_rank(MPI_COMM_WORLD, &c->rank);
        MPI_Comm_size(MPI_COMM_WORLD, &c->size);
    }
#else
    (void)err;
#endif
    return BIKE_OK;
}

int bike_study_comm_all(const bike_study_comm *c, int ok)
{
    int mine = (ok != 0), all = mine;

#ifdef BIKE_MPI
    if (c->mpi && (c->size > 1)) {
        if (MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD) !=
            MPI_SUCCESS) {
            all = 0;
        }
    }
#else
    (void)c;
#endif
    return all;
}

int bike_study_comm_gather(const bike_study_comm *c, const void *send,
                           size_t nsend, void *recv, const size_t *counts,
                           bike_err *err)
{
#ifdef BIKE_MPI
    int *cnt = NULL, *displs = NULL, st = BIKE_OK, r;
    size_t off = 0;

    if (!c->mpi || (c->size == 1)) {
        if (nsend > 0) {
            memcpy(recv, send, nsend);
        }
        return BIKE_OK;
    }
    if (c->rank == 0) {
        cnt = calloc((size_t)c->size, sizeof(*cnt));
        displs = calloc((size_t)c->size, sizeof(*displs));
        if ((cnt == NULL) || (displs == NULL)) {
            st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        for (r = 0; (st == BIKE_OK) && (r < c->size); r++) {
            if ((counts[r] > (size_t)INT_MAX) ||
                (off > (size_t)INT_MAX - counts[r])) {
                st = bike_err_set(err, BIKE_EFAIL,
                                  "the results exceed what one MPI gather "
                                  "moves (%d bytes)",
                                  INT_MAX);
                break;
            }
            cnt[r] = (int)counts[r];
            displs[r] = (int)off;
            off += counts[r];
        }
    }
    if (nsend > (size_t)INT_MAX) {
        st = bike_err_set(err, BIKE_EFAIL,
                          "the results exceed what one MPI gather moves (%d "
                          "bytes)",
                          INT_MAX);
    }
    if (!bike_study_comm_all(c, st == BIKE_OK)) {
        free(cnt);
        free(displs);
        return (st != BIKE_OK) ? st
                               : bike_err_set(err, BIKE_EFAIL,
                                              "another rank failed");
    }
    if (MPI_Gatherv(send, (int)nsend, MPI_BYTE, recv, cnt, displs, MPI_BYTE,
                    0, MPI_COMM_WORLD) != MPI_SUCCESS) {
        st = bike_err_set(err, BIKE_EFAIL, "MPI_Gatherv failed");
    }
    free(cnt);
    free(displs);
    return st;
#else
    (void)c;
    (void)counts;
    (void)err;
    if (nsend > 0) {
        memcpy(recv, send, nsend);
    }
    return BIKE_OK;
#endif
}

void bike_study_comm_close(bike_study_comm *c)
{
#ifdef BIKE_MPI
    if (c->mpi) {
        MPI_Finalize();
        c->mpi = 0;
    }
#else
    (void)c;
#endif
}
