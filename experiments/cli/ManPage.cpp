#include "cli/ManPage.h"

#include <cctype>
#include <vector>

namespace hopperlab {

namespace {

std::vector<CLI::App*> visibleCommands(CLI::App& app) {
    std::vector<CLI::App*> commands;
    for (CLI::App* sub : app.get_subcommands({}))
        if (!sub->get_group().empty()) commands.push_back(sub);
    return commands;
}

std::vector<const CLI::Option*> visibleFlags(const CLI::App& command) {
    std::vector<const CLI::Option*> flags;
    for (const CLI::Option* o : command.get_options())
        if (o->nonpositional() && !o->get_group().empty()) flags.push_back(o);
    return flags;
}

std::vector<const CLI::Option*> positionals(const CLI::App& command) {
    std::vector<const CLI::Option*> arguments;
    for (const CLI::Option* o : command.get_options())
        if (!o->nonpositional()) arguments.push_back(o);
    return arguments;
}

// Every spelling, long first: "--jobs", "-j".
std::vector<std::string> spellings(const CLI::Option& o) {
    std::vector<std::string> names;
    for (const std::string& n : o.get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o.get_snames()) names.push_back("-" + n);
    return names;
}

bool takesValue(const CLI::Option& o) { return o.get_expected_min() > 0; }

// Text as roff prints it: a backslash is \e, a hyphen \- (so that man
// neither hyphenates a flag nor turns it into a dash), and a line starting
// with a period or quote is not taken for a request.
std::string roff(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else out += c;
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
    return out;
}

// "FILE" for the positional `file`: how the synopsis names an argument.
std::string argumentName(const CLI::Option& o) {
    std::string name = o.get_name(true);
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    return name + (o.get_items_expected_max() > 1 ? "..." : "");
}

std::string synopsis(const CLI::App& command) {
    std::string line = ".B hopperlab " + roff(command.get_name()) + "\n";
    for (const CLI::Option* a : positionals(command))
        line += a->get_required() ? ".I " + roff(argumentName(*a)) + "\n"
                                  : ".RI [ " + roff(argumentName(*a)) + " ]\n";
    return line + ".RI [ OPTIONS ]\n";
}

std::string flagEntry(const CLI::Option& o) {
    std::string names;
    for (const std::string& n : spellings(o)) names += (names.empty() ? "" : ", ") + roff(n);
    std::string entry = ".TP\n.B " + names + (takesValue(o) ? " \\fIVALUE\\fR" : "") + "\n";
    return entry + roff(o.get_description()) + "\n";
}

std::string commandSection(const CLI::App& command) {
    std::string section = ".SS " + roff(command.get_name()) + "\n" + synopsis(command) + ".PP\n" +
                          roff(command.get_description()) + "\n";
    for (const CLI::Option* a : positionals(command))
        section += ".TP\n.I " + roff(argumentName(*a)) + "\n" + roff(a->get_description()) + "\n";
    for (const CLI::Option* o : visibleFlags(command)) section += flagEntry(*o);
    return section;
}

// A bash word list: "run check plot".
std::string words(const std::vector<std::string>& list) {
    std::string out;
    for (const std::string& w : list) out += (out.empty() ? "" : " ") + w;
    return out;
}

// One `case` branch: the command's flags, and those that take a value.
std::string completionBranch(const CLI::App& command) {
    std::vector<std::string> flags, valued;
    for (const CLI::Option* o : visibleFlags(command))
        for (const std::string& n : spellings(*o)) {
            flags.push_back(n);
            if (takesValue(*o)) valued.push_back(n);
        }
    return "        " + command.get_name() + ") flags=\"" + words(flags) + "\"; valued=\"" + words(valued) +
           "\" ;;\n";
}

}  // namespace

std::string manPage(CLI::App& app, const std::string& version) {
    // "hopperlab: 2D DEM experiments ...": the part after the program's name.
    const std::string summary = app.get_description().substr(app.get_description().find(": ") + 2);
    std::string page = ".TH HOPPERLAB 1 \"\" \"hopperlab " + roff(version) + "\" \"User Commands\"\n";
    page += ".SH NAME\nhopperlab \\- " + roff(summary) +
            "\n.SH SYNOPSIS\n.B hopperlab\n.I COMMAND\n.RI [ ARGUMENTS ]\n.RI [ OPTIONS ]\n.br\n"
            ".B hopperlab\n.B \\-\\-version\n.SH DESCRIPTION\nhopperlab runs " + roff(summary) +
            ": one command per task below.\n.PP\nEvery command takes \\fB\\-\\-help\\fR. A FILE argument of \\fBrun\\fR and \\fBcheck\\fR may be "
            "\\fB\\-\\fR, for the experiment read from standard input.\n.SH COMMANDS\n";
    for (const CLI::App* command : visibleCommands(app)) page += commandSection(*command);
    page += ".SH EXIT STATUS\n.TP\n.B 0\nDone.\n.TP\n.B 1\nThe work failed (a sample, a figure, a write).\n"
            ".TP\n.B 2\nBad input: a flag, an experiment file or a folder; nothing was written.\n"
            ".SH ENVIRONMENT\n.TP\n.B HOPPERLAB_BUDGET_HOURS\nThe default time budget of run and optimize, in hours "
            "(24).\n.TP\n.B HOPPERLAB_RENDER_MODULE\nThe renderer module's full path, when it is not installed "
            "beside the program.\n.TP\n.B HOPPERLAB_ASSETS\nThe folder of the renderer's fonts and colour maps.\n";
    return page;
}

std::string bashCompletion(CLI::App& app) {
    std::vector<std::string> commands;
    for (const CLI::App* command : visibleCommands(app)) commands.push_back(command->get_name());
    std::string script =
        "# bash completion for hopperlab, generated by `hopperlab --bash-completion`\n"
        "_hopperlab() {\n"
        "    local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" flags valued\n"
        "    if ((COMP_CWORD == 1)); then\n"
        "        COMPREPLY=($(compgen -W \"" + words(commands) + " --help --version\" -- \"$cur\"))\n"
        "        return\n"
        "    fi\n"
        "    case \"${COMP_WORDS[1]}\" in\n";
    for (const CLI::App* command : visibleCommands(app)) script += completionBranch(*command);
    script +=
        "        *) return ;;\n"
        "    esac\n"
        "    if [[ \" $valued \" == *\" $prev \"* || $cur != -* ]]; then\n"
        "        COMPREPLY=($(compgen -f -- \"$cur\"))\n"
        "    else\n"
        "        COMPREPLY=($(compgen -W \"$flags\" -- \"$cur\"))\n"
        "    fi\n"
        "}\n"
        "complete -o filenames -F _hopperlab hopperlab\n";
    return script;
}

}  // namespace hopperlab
