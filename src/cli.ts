// The `casteljau` command line: see README "CLI".
process.exitCode = 0;
