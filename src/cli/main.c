/* main.c: entry point; dispatches to the subcommand table in cli.c. */
#include "bike_cli.h"

int bike_cli_main(int argc, char **argv);

int main(int argc, char **argv)
{
    return bike_cli_main(argc, argv);
}
