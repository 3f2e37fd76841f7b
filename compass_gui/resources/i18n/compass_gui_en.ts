<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
    <context>
        <name>Backup</name>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n card</numerusform>
                <numerusform>%n cards</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>BackupDialog</name>
        <message numerus="yes">
            <source>%n byte(s)</source>
            <translation>
                <numerusform>%n byte</numerusform>
                <numerusform>%n bytes</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Book</name>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: the card has no λ; their deviations are used</source>
            <translation>
                <numerusform>%n deflector reading left out: the card has no λ; their deviations are used</numerusform>
                <numerusform>%n deflector readings left out: the card has no λ; their deviations are used</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: it has no shore reading; their deviations are used</source>
            <translation>
                <numerusform>%n deflector reading left out: it has no shore reading; their deviations are used</numerusform>
                <numerusform>%n deflector readings left out: it has no shore reading; their deviations are used</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>No checks to use yet (%n excluded): {advice}</source>
            <translation>
                <numerusform>No checks to use yet (%n excluded): {advice}</numerusform>
                <numerusform>No checks to use yet (%n excluded): {advice}</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n check</numerusform>
                <numerusform>%n checks</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° from %n check(s); the table would change by at most {change:.1f}°, {tolerance})</source>
            <translation>
                <numerusform>The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° from %n check; the table would change by at most {change:.1f}°, {tolerance})</numerusform>
                <numerusform>The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° from %n checks; the table would change by at most {change:.1f}°, {tolerance})</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>BookReport</name>
        <message numerus="yes">
            <source>From %n check(s): B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; its table off by up to {change:.1f}° (tolerance {tolerance:g}°).</source>
            <translation>
                <numerusform>From %n check: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; its table off by up to {change:.1f}° (tolerance {tolerance:g}°).</numerusform>
                <numerusform>From %n checks: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; its table off by up to {change:.1f}° (tolerance {tolerance:g}°).</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of {first} to {last}</source>
            <translation>
                <numerusform>%n check of {first} to {last}</numerusform>
                <numerusform>%n checks of {first} to {last}</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) in the compass log cannot be read and are not printed here (kept in the log untouched).</source>
            <translation>
                <numerusform>%n check in the compass log cannot be read and are not printed here (kept in the log untouched).</numerusform>
                <numerusform>%n checks in the compass log cannot be read and are not printed here (kept in the log untouched).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>BookView</name>
        <message numerus="yes">
            <source>%n check(s) in the book</source>
            <translation>
                <numerusform>%n check in the book</numerusform>
                <numerusform>%n checks in the book</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>CardView</name>
        <message numerus="yes">
            <source>Valid until {date}: expired %n day(s) ago.</source>
            <translation>
                <numerusform>Valid until {date}: expired %n day ago.</numerusform>
                <numerusform>Valid until {date}: expired %n days ago.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Valid until {date} (%n day(s) left).</source>
            <translation>
                <numerusform>Valid until {date} (%n day left).</numerusform>
                <numerusform>Valid until {date} (%n days left).</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>The card is %n day old (limit {limit}).</numerusform>
                <numerusform>The card is %n days old (limit {limit}).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Figures</name>
        <message numerus="yes">
            <source>σ = {sigma:.2f}° (%n degrees of freedom)</source>
            <translation>
                <numerusform>σ = {sigma:.2f}° (%n degrees of freedom)</numerusform>
                <numerusform>σ = {sigma:.2f}° (%n degrees of freedom)</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Flow</name>
        <message numerus="yes">
            <source>The residual swing needs deviations on %n more heading(s) (at least eight, any headings)</source>
            <translation>
                <numerusform>The residual swing needs deviations on %n more heading (at least eight, any headings)</numerusform>
                <numerusform>The residual swing needs deviations on %n more headings (at least eight, any headings)</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>; Airy's sequence in %n steps</source>
            <translation>
                <numerusform>; Airy's sequence in %n steps</numerusform>
                <numerusform>; Airy's sequence in %n steps</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>; %n suspect reading(s)</source>
            <translation>
                <numerusform>; %n suspect reading</numerusform>
                <numerusform>; %n suspect readings</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Readings aboard on %n more heading(s) are needed (eight in all, spread round the compass)</source>
            <translation>
                <numerusform>Readings aboard on %n more heading are needed (eight in all, spread round the compass)</numerusform>
                <numerusform>Readings aboard on %n more headings are needed (eight in all, spread round the compass)</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n reading(s) without a deviation were left out: λ comes from the {observed} with their deviations</source>
            <translation>
                <numerusform>%n reading without a deviation were left out: λ comes from the {observed} with their deviations</numerusform>
                <numerusform>%n readings without a deviation were left out: λ comes from the {observed} with their deviations</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>FlowWizard</name>
        <message numerus="yes">
            <source>An unfinished survey of {date} was found (%n observation(s) recorded).</source>
            <translation>
                <numerusform>An unfinished survey of {date} was found (%n observation recorded).</numerusform>
                <numerusform>An unfinished survey of {date} was found (%n observations recorded).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>FullWizard</name>
        <message numerus="yes">
            <source>%n heading(s) (at least {needed})</source>
            <translation>
                <numerusform>%n heading (at least {needed})</numerusform>
                <numerusform>%n headings (at least {needed})</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Geomag</name>
        <message numerus="yes">
            <source>%n day(s)</source>
            <translation>
                <numerusform>%n day</numerusform>
                <numerusform>%n days</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>HistoryView</name>
        <message numerus="yes">
            <source>The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° from %n check(s) (the stars on the plot: its estimate at each check since the card).</source>
            <translation>
                <numerusform>The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° from %n check (the stars on the plot: its estimate at each check since the card).</numerusform>
                <numerusform>The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° from %n checks (the stars on the plot: its estimate at each check since the card).</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n card(s) since {first}.</source>
            <translation>
                <numerusform>%n card since {first}.</numerusform>
                <numerusform>%n cards since {first}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card in force is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>The card in force is %n day old (limit {limit}).</numerusform>
                <numerusform>The card in force is %n days old (limit {limit}).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Log</name>
        <message numerus="yes">
            <source>%n compass(es)</source>
            <translation>
                <numerusform>%n compass</numerusform>
                <numerusform>%n compasses</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n card</numerusform>
                <numerusform>%n cards</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n survey(s)</source>
            <translation>
                <numerusform>%n survey</numerusform>
                <numerusform>%n surveys</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n observation(s)</source>
            <translation>
                <numerusform>%n observation</numerusform>
                <numerusform>%n observations</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of the compass error</source>
            <translation>
                <numerusform>%n check of the compass error</numerusform>
                <numerusform>%n checks of the compass error</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>ReadingsPage</name>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s), spread {spread:.2f}.</source>
            <translation>
                <numerusform>Shore: mean {mean:.2f} of %n reading, spread {spread:.2f}.</numerusform>
                <numerusform>Shore: mean {mean:.2f} of %n readings, spread {spread:.2f}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s).</source>
            <translation>
                <numerusform>Shore: mean {mean:.2f} of %n reading.</numerusform>
                <numerusform>Shore: mean {mean:.2f} of %n readings.</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>SurveyReport</name>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degrees of freedom).</source>
            <translation>
                <numerusform>σ of one deviation {sigma:.2f}° (%n degrees of freedom).</numerusform>
                <numerusform>σ of one deviation {sigma:.2f}° (%n degrees of freedom).</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Swing</name>
        <message numerus="yes">
            <source>λ rests on deflector readings on only %n heading(s)</source>
            <translation>
                <numerusform>λ rests on deflector readings on only %n heading</numerusform>
                <numerusform>λ rests on deflector readings on only %n headings</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Workspace</name>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n check</numerusform>
                <numerusform>%n checks</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>_Fit</name>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degree(s) of freedom)</source>
            <translation>
                <numerusform>σ of one deviation {sigma:.2f}° (%n degree of freedom)</numerusform>
                <numerusform>σ of one deviation {sigma:.2f}° (%n degrees of freedom)</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>plots</name>
        <message numerus="yes">
            <source>card %n day(s) old</source>
            <translation>
                <numerusform>card %n day old</numerusform>
                <numerusform>card %n days old</numerusform>
            </translation>
        </message>
    </context>
</TS>
