#pragma once
/// The rotkit application: builds the CLI11 app from the command table, runs the chosen
/// subcommand and maps failures to exit codes (0 ok, 1 bad data or I/O error, 2 usage error).
namespace rotkit::cli {

int main(int argc, char** argv);

}  // namespace rotkit::cli
