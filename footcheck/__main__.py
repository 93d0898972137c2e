from footcheck.cli import main

main()
