"""cli._app_for: the app cut down to the command being run is that command, unchanged.

typer builds every registered command's options at each run; footcheck builds only the one
named first on the command line (start-up, issue 12). Each command must keep its options,
defaults and help, and anything that names no command must get the whole app.
"""

import typer.main

from footcheck import cli


def _signature(command) -> list[tuple]:
    return [
        (p.name, tuple(p.opts), tuple(p.secondary_opts), repr(p.default), p.required)
        for p in command.params
    ]


def test_every_command_is_built_the_same_alone() -> None:
    full = typer.main.get_command(cli.app)
    assert len(full.commands) == len(cli.app.registered_commands)
    for name, command in full.commands.items():
        one = typer.main.get_command(cli._app_for([name, "x"]))
        assert list(one.commands) == [name]
        alone = one.commands[name]
        assert _signature(alone) == _signature(command)
        assert alone.help == command.help
        assert _signature(one) == _signature(full)  # the root options (--version)


def test_no_command_first_gives_the_whole_app() -> None:
    for args in ([], ["--help"], ["--version"], ["no-such-command"]):
        assert cli._app_for(args) is cli.app


def test_a_run_through_the_cut_app_exits_as_before(capsys) -> None:
    assert cli._run(["validate", "--help"]) == 0
    assert "Usage: footcheck validate" in capsys.readouterr().out
    assert cli._run(["validate", "--no-such-option"]) == cli.EXIT_INPUT
    assert "No such option" in capsys.readouterr().err
